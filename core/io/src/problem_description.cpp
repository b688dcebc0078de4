#include "coopt/io/problem_description.h"

#include "coopt/io/settings.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace coopt::io {
namespace {

std::string number(double v) {
  if (std::isinf(v) || std::abs(v) >= 1e19) return v > 0 ? "inf" : "-inf";  // 1e20: none (coopt::kInf)
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

void variables(std::ostream& out, const std::string& title, const std::vector<std::string>& names,
               const std::vector<std::string>& units, const Box& bounds) {
  out << title << ":" << (names.empty() ? " none" : "") << "\n";
  for (size_t i = 0; i < names.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    out << "  " << names[i] << " [" << (units.empty() ? "?" : units[i]) << "]  in ["
        << number(bounds.lower(k)) << ", " << number(bounds.upper(k)) << "]\n";
  }
}

void rows(std::ostream& out, const std::string& title, const LinearKnotConstraint& bc,
          const std::vector<std::string>& names) {
  out << title << ":" << (bc.rows() == 0 ? " none" : "") << "\n";
  for (int r = 0; r < bc.rows(); ++r) {
    std::string lhs;
    for (Eigen::Index c = 0; c < bc.A.cols(); ++c) {
      const double a = bc.A(r, c);
      if (a == 0.0) continue;
      lhs += (lhs.empty() ? "" : " + ") + (a == 1.0 ? "" : number(a) + " ") + names[c];
    }
    out << "  " << lhs << " = " << number(bc.b(r)) << "\n";
  }
}

// "[lo, hi]" if every output has the same bounds, else one pair per output.
std::string termBounds(const NamedConstraint& c) {
  const auto pair = [&](Eigen::Index i) { return "[" + number(c.lower(i)) + ", " + number(c.upper(i)) + "]"; };
  if (c.lower.size() == 0) return "[]";
  bool same = true;
  for (Eigen::Index i = 1; i < c.lower.size(); ++i) same = same && c.lower(i) == c.lower(0) && c.upper(i) == c.upper(0);
  if (same) return pair(0);
  std::string all;
  for (Eigen::Index i = 0; i < c.lower.size(); ++i) all += (i ? ", " : "") + pair(i);
  return all;
}

// One line per named constraint of a kind: name, unit, outputs, bounds, description, key.
template <typename C>
void namedConstraints(std::ostream& out, const std::string& title, const std::vector<const C*>& terms) {
  if (terms.empty()) return;  // only the kinds the problem has (constraintTerms says when it has none)
  out << title << ":\n";
  for (const C* c : terms) {
    const int outputs = c->function->numOutputs();
    out << "  " << c->name << " [" << (c->unit.empty() ? "?" : c->unit) << "]"
        << (outputs > 1 ? " (" + std::to_string(outputs) + " outputs)" : "") << "  in " << termBounds(*c);
    if (!c->description.empty()) out << "  " << c->description;
    out << "  (--set constraint." << c->name << "=LO:HI)\n";
  }
}

template <typename C>
std::vector<const C*> pointers(const std::vector<C>& terms) {
  std::vector<const C*> out;
  for (const C& c : terms) out.push_back(&c);
  return out;
}

void constraintTerms(std::ostream& out, const TrajectoryProblem& p) {
  if (p.path_constraints.empty() && p.boundary_constraints.empty() && p.design_constraints.empty()) {
    out << "named constraints (path, boundary, integral, design): none\n";
    return;
  }
  std::vector<const BoundaryConstraint*> boundary, integral;
  for (const BoundaryConstraint& c : p.boundary_constraints) (c.integral_state >= 0 ? integral : boundary).push_back(&c);
  namedConstraints(out, "path constraints (at every node)", pointers(p.path_constraints));
  namedConstraints(out, "boundary constraints (on x_0, x_N, p, t_f)", boundary);
  namedConstraints(out, "integral constraints (over [0, t_f])", integral);
  namedConstraints(out, "design constraints (on p)", pointers(p.design_constraints));
}

void costTerms(std::ostream& out, const TrajectoryProblem& p) {
  if (p.mayer_terms.empty()) return;  // the cost line above says it all
  out << "cost terms (the objective adds weight * term):\n";
  for (const MayerTerm& m : p.mayer_terms) {
    out << "  " << m.name << "  weight " << number(m.weight);
    if (!m.description.empty()) out << "  " << m.description;
    out << "  (--set cost." << m.name << "_weight=W)\n";
  }
}

}  // namespace

std::string sizesLine(const TrajectoryProblem& p) {
  return std::to_string(p.plant->numStates()) + " states, " + std::to_string(p.plant->numInputs()) +
         " inputs, " + std::to_string(p.plant->numParams()) + " parameters";
}

void describeProblem(std::ostream& out, const TrajectoryProblem& p) {
  const std::vector<std::string> states = p.plant->stateNames();
  out << p.name << ": " << p.description << "\n" << sizesLine(p) << "\n";
  variables(out, "states", states, p.state_units, p.state_bounds);
  variables(out, "inputs", p.plant->inputNames(), p.input_units, p.input_bounds);
  variables(out, "design parameters", p.plant->paramNames(), p.param_units, p.param_bounds);
  const Eigen::VectorXd constants = p.plant->constantValues();
  const std::vector<std::string> constant_names = p.plant->constantNames(), constant_units = p.plant->constantUnits();
  out << "model constants (the solve reports dJ*/dc for each):" << (constants.size() == 0 ? " none" : "") << "\n";
  for (Eigen::Index i = 0; i < constants.size(); ++i)
    out << "  " << constant_names[i] << " = " << number(constants(i)) << " " << constant_units[i] << "\n";
  rows(out, "initial conditions", p.initial, states);
  rows(out, "final conditions", p.final, states);
  constraintTerms(out, p);
  out << "cost: " << (p.cost_description.empty() ? "(not described)" : p.cost_description) << "\n";
  costTerms(out, p);
  if (p.reference.kind != ReferenceKind::kNone)
    out << "reference optimum: " << number(p.reference.value) << " (SI, " << toString(p.reference.kind)
        << (p.reference.kind == ReferenceKind::kPublished ? ", +-" + number(p.reference.uncertainty) : "") << "; "
        << p.reference.source << ")\n";
  out << "duration: [" << number(p.min_duration) << ", " << number(p.max_duration)
      << "] s; free steps within [" << number(p.min_step) << ", " << number(p.max_step) << "] s\n";
  out << "defaults: " << p.defaults.knots << " knots, " << toString(p.defaults.transcription) << ", "
      << toString(p.defaults.formulation)
      << " parameters, " << toString(p.defaults.time_steps) << " steps, "
      << toString(p.defaults.quadrature) << " quadrature\n";
  out << "verification: " << states[p.headline_state] << " within " << number(p.headline_tolerance)
      << " " << p.headline_unit << " of the re-simulation; bounds kept to 1e-08 at the nodes and to "
      << number(p.bound_tolerance) << " between them, of each typical magnitude\n";
  out << "settings (--set KEY=VALUE):";
  for (const std::string& key : settingKeys(p)) out << " " << key;
  out << "\n";
}

}  // namespace coopt::io
