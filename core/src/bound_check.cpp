#include "coopt/bound_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace coopt {
namespace {

double outside(double v, double lo, double hi) {
  if (!std::isfinite(v)) return std::numeric_limits<double>::infinity();
  return std::max({lo - v, v - hi, 0.0});
}

// Keeps the worse of `worst` and a crossing of `amount` (> 0) relative to `typical`.
template <typename Label>
void keepWorse(BoundViolation& worst, double amount, double typical, const Label& label) {
  if (!(amount > 0.0)) return;
  const double relative = amount / typical;
  if (worst.any() && !(relative > worst.relative)) return;
  worst = {amount, relative, label()};
}

std::string atTime(const std::string& name, double t) {
  char text[64];
  std::snprintf(text, sizeof text, " at t = %.6g s", t);
  return name + text;
}

// The worst crossing of `box` by the rows of `values` (a column per quantity).
BoundViolation worstSampled(const Eigen::VectorXd& t, const Eigen::MatrixXd& values, const Box& box,
                            const Eigen::VectorXd& typical, const std::vector<std::string>& names) {
  BoundViolation worst;
  for (Eigen::Index r = 0; r < values.rows(); ++r)
    for (Eigen::Index c = 0; c < values.cols(); ++c)
      keepWorse(worst, outside(values(r, c), box.lower(c), box.upper(c)), typical(c),
                [&] { return atTime(names[c], t(r)); });
  return worst;
}

BoundViolation worse(BoundViolation a, BoundViolation b) { return b.relative > a.relative || !a.any() ? b : a; }

}  // namespace

BoundViolation worstVariableBound(DesignCollocation& nlp, const double* z) {
  const int n = nlp.numVariables();
  Eigen::VectorXd lo(n), hi(n);
  nlp.variableBounds(lo, hi);
  const Eigen::VectorXd typical = nlp.typicalMagnitudes();
  BoundViolation worst;
  for (int i = 0; i < n; ++i)
    keepWorse(worst, outside(z[i], lo(i), hi(i)), typical(i), [&] { return nlp.variableLabel(i, z); });
  return worst;
}

void addSampledBounds(const TrajectoryProblem& problem, const Eigen::VectorXd& state_typical,
                      const Eigen::VectorXd& input_typical, const VerificationReport& v, BoundCheck& check) {
  const std::vector<std::string> states = problem.plant->stateNames(), inputs = problem.plant->inputNames();
  check.collocation =
      worse(worstSampled(v.sample_t, v.sample_x_collocation, problem.state_bounds, state_typical, states),
            worstSampled(v.sample_t, v.sample_u, problem.input_bounds, input_typical, inputs));
  check.resimulation = worstSampled(v.sample_t, v.sample_x, problem.state_bounds, state_typical, states);
}

}  // namespace coopt
