#include "coopt/design_sensitivity.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace coopt {
namespace {

double sumAt(const Eigen::VectorXd& v, const std::vector<int>& indices) {
  double sum = 0.0;
  for (int i : indices) sum += v(i);
  return sum;
}

// The problem with the plant's constants appended to its parameters, each fixed at its value.
TrajectoryProblem withConstantsAsParameters(const TrajectoryProblem& problem,
                                            std::shared_ptr<const Plant> promoted) {
  const Eigen::VectorXd c = problem.plant->constantValues();
  const Eigen::Index np = problem.plant->numParams(), nc = c.size();
  TrajectoryProblem q = problem;
  q.plant = std::move(promoted);
  q.param_bounds.lower.conservativeResize(np + nc);
  q.param_bounds.upper.conservativeResize(np + nc);
  q.param_bounds.lower.tail(nc) = c;
  q.param_bounds.upper.tail(nc) = c;
  if (!q.param_units.empty())
    for (const std::string& unit : problem.plant->constantUnits()) q.param_units.push_back(unit);
  q.initial_guess = [guess = problem.initial_guess, c](int knots) {
    Trajectory t = guess(knots);
    t.p.conservativeResize(t.p.size() + c.size());
    t.p.tail(c.size()) = c;
    return t;
  };
  return q;
}

// dJ*/dc for each model constant: the Lagrangian's gradient over the constants' columns of
// the same transcription with the constants as (fixed) parameters, at the same point and
// multipliers. The promoted NLP's rows are the original's, except that an augmented one
// has a defect row per constant copy: c' = 0 there, and moving every copy together keeps
// those rows at 0, so their multipliers do not enter and are left at 0.
std::vector<ParameterSensitivity> constantSensitivities(const TrajectoryProblem& problem, PhaseCollocation& nlp,
                                                        const double* z, const Eigen::VectorXd& lambda) {
  std::shared_ptr<const Plant> promoted_plant = problem.plant->withConstantsAsParameters();
  if (!promoted_plant) return {};
  const TrajectoryProblem q = withConstantsAsParameters(problem, promoted_plant);
  const PhaseCollocation::WithoutHessian jacobian_only;  // one Jacobian is all it evaluates
  PhaseCollocation promoted(q, nlp.options(), jacobian_only);
  const Eigen::VectorXd c = problem.plant->constantValues();
  Trajectory t = nlp.trajectory(z);
  t.p.conservativeResize(t.p.size() + c.size());
  t.p.tail(c.size()) = c;
  const Eigen::VectorXd zq = promoted.pack(t);

  Eigen::VectorXd lq = Eigen::VectorXd::Zero(promoted.numConstraints());
  const int nx = nlp.transcribedPlant().numStates();
  for (int i = 0; i < nlp.numIntervals(); ++i)
    for (int b = 0; b < nlp.numDefectBlocks(); ++b)
      for (int s = 0; s < nx; ++s) lq(promoted.defectRow(i, b, s)) = lambda(nlp.defectRow(i, b, s));
  for (int i = 0; i < nlp.numIntervals(); ++i)  // path constraints at the midpoints, the same in both
    for (int k = 0; k < nlp.numMidpointConstraintRows(); ++k)
      lq(promoted.midpointConstraintRow(i, k)) = lambda(nlp.midpointConstraintRow(i, k));
  const int others = nlp.numConstraints() - nlp.numDefectRows();
  lq.tail(others) = lambda.tail(others);

  const Eigen::VectorXd grad = lagrangianGradient(promoted, zq.data(), lq);
  const std::vector<std::string> names = problem.plant->constantNames(), units = problem.plant->constantUnits();
  std::vector<ParameterSensitivity> out;
  const int np = problem.plant->numParams();
  for (Eigen::Index j = 0; j < c.size(); ++j)
    out.push_back({names[j], "model constant", c(j), sumAt(grad, promoted.parameterColumns(np + static_cast<int>(j))),
                   j < static_cast<Eigen::Index>(units.size()) ? units[j] : ""});
  return out;
}

}  // namespace

Eigen::VectorXd lagrangianGradient(Nlp& nlp, const double* z, const Eigen::VectorXd& lambda) {
  Eigen::VectorXd grad(nlp.numVariables());
  std::vector<double> jac(nlp.jacobianRows().size());
  if (!nlp.objectiveGradient(z, grad.data()) || !nlp.jacobianValues(z, jac.data()))
    throw std::runtime_error("the Lagrangian's gradient is not finite at the solution");
  for (size_t k = 0; k < jac.size(); ++k) grad(nlp.jacobianCols()[k]) += jac[k] * lambda(nlp.jacobianRows()[k]);
  return grad;
}

std::vector<ParameterSensitivity> designSensitivities(const TrajectoryProblem& problem, PhaseCollocation& nlp,
                                                      const double* z, const Multipliers& m) {
  const Eigen::VectorXd grad = lagrangianGradient(nlp, z, m.constraints);
  const Trajectory t = nlp.trajectory(z);
  const std::vector<std::string> names = problem.plant->paramNames();
  std::vector<ParameterSensitivity> out;
  for (int j = 0; j < problem.plant->numParams(); ++j) {
    const std::vector<int> columns = nlp.parameterColumns(j);
    const double lo = problem.param_bounds.lower(j), hi = problem.param_bounds.upper(j), v = t.p(j);
    // At a bound is where its multiplier outweighs the other's and the value is within
    // 1e-4 of the range (Ipopt stops ~mu / z_L inside a bound, and the augmented
    // formulation's copies each carry 1/(nodes) of the multiplier).
    // With an infinite bound the range is the value's own magnitude; that bound is never active.
    const double range = std::isfinite(hi - lo) ? hi - lo : std::max(1.0, std::abs(v));
    const double zl = sumAt(m.lower, columns), zu = sumAt(m.upper, columns), near = 1e-4 * range;
    ParameterSensitivity s{names[j], "interior", v, sumAt(grad, columns),
                           j < static_cast<int>(problem.param_units.size()) ? problem.param_units[j] : ""};
    if (lo == hi) {
      s.kind = "fixed";
    } else if (std::isfinite(lo) && v - lo <= near && zl >= zu) {
      s.kind = "lower bound";
      s.derivative = zl;
    } else if (std::isfinite(hi) && hi - v <= near && zu > zl) {
      s.kind = "upper bound";
      s.derivative = -zu;
    }
    out.push_back(s);
  }
  for (ParameterSensitivity& s : constantSensitivities(problem, nlp, z, m.constraints)) out.push_back(std::move(s));
  return out;
}

namespace {

// Near: within the solver's reach of the bound. An interior point stops short of an active
// bound by about its tolerance, more when the multiplier is spread over many nodes (the
// floor of brachistochrone_floor: a few 1e-6 m), and Ipopt's inactive multipliers are small,
// not zero; so activity asks for both nearness and a multiplier.
bool nearBound(double value, double bound) {
  return std::abs(bound) < 1e19 && std::abs(value - bound) <= 1e-5 * std::max(1.0, std::abs(bound));
}

}  // namespace

std::vector<ConstraintSensitivity> constraintSensitivities(PhaseCollocation& nlp, const double* z,
                                                           const Eigen::VectorXd& lambda) {
  Eigen::VectorXd g(nlp.numConstraints());
  if (!nlp.constraints(z, g.data())) throw std::runtime_error("the constraints cannot be evaluated at the optimum");
  std::vector<ConstraintSensitivity> out;
  std::vector<std::pair<const NamedConstraint*, int>> keys;  // one entry per (constraint, output)
  std::vector<std::vector<int>> rows;
  const auto addRow = [&](int r, const char* kind, const NamedConstraint* c, int output) {
    const std::pair key{c, output};
    auto at = std::find(keys.begin(), keys.end(), key);
    if (at == keys.end()) {
      keys.push_back(key);
      rows.emplace_back();
      ConstraintSensitivity s;
      s.name = c->name;
      s.kind = kind;
      s.output = output;
      s.lower = c->lower(output);
      s.upper = c->upper(output);
      s.unit = c->unit;
      s.value = g(r);
      out.push_back(s);
      at = keys.end() - 1;
    }
    rows[at - keys.begin()].push_back(r);
  };
  for (int r = nlp.firstTermRow(); r < nlp.numConstraints(); ++r) {
    const PhaseCollocation::TermRow t = nlp.termRow(r);
    addRow(r, t.kind, t.constraint, t.output);
  }
  // A path constraint's rows at the Hermite-Simpson midpoints (PathConstraint::at_midpoints)
  // share its price with its node rows.
  for (int i = 0; i < nlp.numIntervals(); ++i)
    for (int k = 0; k < nlp.numMidpointConstraintRows(); ++k) {
      const auto [c, output] = nlp.midpointConstraint(k);
      addRow(nlp.midpointConstraintRow(i, k), "path", c, output);
    }
  for (size_t k = 0; k < out.size(); ++k) {
    ConstraintSensitivity& s = out[k];
    // The node nearest a bound, and the multipliers' sum: a uniform move of the bound.
    const auto slack = [&](double v) { return std::min(std::abs(v - s.lower), std::abs(s.upper - v)); };
    double largest = 0.0;
    for (int r : rows[k]) {
      if (slack(g(r)) < slack(s.value)) s.value = g(r);
      s.derivative -= lambda(r);
      largest = std::max(largest, std::abs(lambda(r)));
    }
    for (int r : rows[k])
      if (std::abs(lambda(r)) >= 1e-3 * largest && largest > 0.0 && (nearBound(g(r), s.upper) || nearBound(g(r), s.lower)))
        ++s.active_nodes;
    if (s.lower == s.upper) s.active = "equality";
    else if (s.derivative < 0.0 && nearBound(s.value, s.upper)) s.active = "upper";  // lambda > 0 presses on the upper
    else if (s.derivative > 0.0 && nearBound(s.value, s.lower)) s.active = "lower";
    if (s.kind != "path") s.active_nodes = 0;
  }
  return out;
}

}  // namespace coopt
