#include "coopt/bound_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "coopt/typical_magnitude.h"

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

BoundViolation worstVariableBound(PhaseCollocation& nlp, const double* z) {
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

namespace {

BoundViolation worstPathSample(const TrajectoryProblem& problem, const Eigen::VectorXd& p, const Eigen::VectorXd& t,
                               const Eigen::MatrixXd& x, const Eigen::MatrixXd& u) {
  BoundViolation worst;
  for (const PathConstraint& c : problem.path_constraints) {
    const TermFunction& g = *c.function;
    const int kx = g.numStates(), nu = g.numInputs(), kp = g.numParams(), m = g.numOutputs();
    Eigen::VectorXd args(g.numArguments()), out(m);
    for (Eigen::Index r = 0; r < t.size(); ++r) {
      args.head(kx) = x.row(r).head(kx).transpose();
      args.segment(kx, nu) = u.row(r).transpose();
      args.segment(kx + nu, kp) = p.head(kp);
      args(kx + nu + kp) = t(r);
      g.evaluate(args.data(), out.data());
      for (int k = 0; k < m; ++k) {
        const double typical = typicalMagnitude(c.lower(k), c.upper(k), 0.0);
        const std::string name = "path constraint " + c.name + (m > 1 ? "[" + std::to_string(k) + "]" : "");
        keepWorse(worst, outside(out(k), c.lower(k), c.upper(k)), typical, [&] { return atTime(name, t(r)); });
      }
    }
  }
  return worst;
}

}  // namespace

void addSampledPathConstraints(const TrajectoryProblem& problem, const Eigen::VectorXd& p, const VerificationReport& v,
                               BoundCheck& check) {
  if (problem.path_constraints.empty() || v.sample_u.rows() != v.sample_t.size()) return;
  check.collocation = worse(check.collocation, worstPathSample(problem, p, v.sample_t, v.sample_x_collocation, v.sample_u));
  check.resimulation = worse(check.resimulation, worstPathSample(problem, p, v.sample_t, v.sample_x, v.sample_u));
}

}  // namespace coopt
