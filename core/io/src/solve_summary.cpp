#include "coopt/io/solve_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace coopt::io {
namespace {

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// The objective's display unit, else its SI unit (empty if it has none).
std::string displayUnit(const study::ProblemIdentity& p) {
  return p.objective_display_unit.empty() ? p.objective_unit : p.objective_display_unit;
}

double displayScale(const study::ProblemIdentity& p) {
  return p.objective_display_unit.empty() ? 1.0 : p.objective_display_scale;
}

// "265.794 ms": an SI objective value in the display unit.
std::string objectiveText(const study::ProblemIdentity& p, double si, const char* fmt = "%.9g") {
  const std::string unit = displayUnit(p);
  return format(fmt, si * displayScale(p)) + (unit.empty() ? "" : " " + unit);
}

// The objective against a closed form or a published figure: its error, and whether a
// published figure's rounding covers it.
void printReference(std::ostream& out, const study::SolveReport& r) {
  const ReferenceObjective& ref = r.problem.reference;
  if (ref.kind == ReferenceKind::kNone || !r.hasIterate()) return;
  const double error = study::referenceError(r);
  out << "reference     " << objectiveText(r.problem, ref.value, "%.12g") << " (" << toString(ref.kind);
  if (ref.kind == ReferenceKind::kPublished) out << ", +-" << objectiveText(r.problem, ref.uncertainty, "%.3g");
  out << "; " << ref.source << "): error " << objectiveText(r.problem, error, "%+.3g");
  if (ref.kind == ReferenceKind::kPublished)
    out << (std::abs(error) <= ref.uncertainty ? ", within its rounding" : ", OUTSIDE its rounding");
  out << "\n";
}

// A derivative check's verdict and its worst entries, named.
void printDerivativeCheck(std::ostream& out, const char* where, const DerivativeCheck& c) {
  out << "derivatives   at " << where << ": largest relative error gradient " << format("%.2g", c.gradient_error)
      << ", Jacobian " << format("%.2g", c.jacobian_error) << ", Hessian " << format("%.2g", c.hessian_error)
      << " (tolerance " << format("%.0e", c.tolerance) << "): " << (c.passed() ? "PASSED" : "FAILED")
      << (c.finite ? "" : " (not finite at a perturbed point)") << "\n";
  for (const auto* worst : {&c.worst_gradient, &c.worst_jacobian, &c.worst_hessian})
    for (const DerivativeError& e : *worst)
      if (e.error > c.tolerance)
        out << "  " << format("%9.2e", e.error) << "  " << e.what << ": exact " << format("%.9g", e.exact)
            << ", differences " << format("%.9g", e.difference) << "\n";
}

// One line per figure, a design parameter's in the problem's display units (the bat: ms/g),
// a model constant's per SI unit of the constant.
void printSensitivities(std::ostream& out, const study::SolveReport& report) {
  if (report.sensitivities.empty()) return;
  const study::ProblemIdentity& r = report.problem;
  const std::string objective = displayUnit(r);
  out << "sensitivity   d" << r.objective_name << "*/d(bound or constant), first order (from the multipliers):\n";
  int width = 10;  // the names' column, as wide as the longest
  for (const ParameterSensitivity& s : report.sensitivities) width = std::max(width, static_cast<int>(s.name.size()));
  for (const ParameterSensitivity& s : report.sensitivities) {
    const bool design = s.kind != "model constant";
    const double scale = design ? r.param_display_scale : 1.0;
    const std::string unit = design && !r.param_unit.empty() ? r.param_unit : s.unit;
    char line[160];
    std::snprintf(line, sizeof line, "  %-*s %-15s %10.5g %-6s %+11.4g %s/%s\n", width, s.name.c_str(), s.kind.c_str(),
                  s.value * scale, unit.c_str(), s.derivative * displayScale(r) / scale,
                  objective.empty() ? "1" : objective.c_str(), unit.empty() ? "1" : unit.c_str());
    out << line;
  }
}

// A term's bound: 1e20 or more is none (coopt::kInf).
std::string termBound(double v, double scale) {
  return std::abs(v) >= 1e19 ? (v > 0 ? "inf" : "-inf") : format("%.6g", v * scale);
}

// "kg", or "(1/kg)" and "(N^2 s)": a unit that can follow a "/" unambiguously.
std::string perUnit(const std::string& unit) {
  if (unit.empty()) return "1";
  return unit.find_first_of("/ *") == std::string::npos ? unit : "(" + unit + ")";
}

// One line per output of each named constraint: its value at the optimum, its bounds, the
// side that is active and dJ*/d(that bound), in the objective's display unit per the
// constraint's unit. A constraint in the parameters' SI unit (a mass budget in kg) is shown
// in their display unit (g), like the parameters.
void printConstraints(std::ostream& out, const study::SolveReport& report) {
  if (report.constraints.empty()) return;
  const study::ProblemIdentity& r = report.problem;
  const std::string objective = displayUnit(r);
  const bool params_share_unit =
      !r.param_unit.empty() && !r.param_units.empty() &&
      std::all_of(r.param_units.begin(), r.param_units.end(), [&](const std::string& u) { return u == r.param_units[0]; });
  out << "constraints   value, bounds, active side, d" << r.objective_name
      << "*/d(active bound), first order (from the multipliers):\n";
  const auto label = [&](const ConstraintSensitivity& c) {
    int outputs = 0;
    for (const ConstraintSensitivity& d : report.constraints) outputs += d.name == c.name;
    return outputs > 1 ? c.name + "[" + std::to_string(c.output) + "]" : c.name;
  };
  int width = 10;
  for (const ConstraintSensitivity& c : report.constraints) width = std::max(width, static_cast<int>(label(c).size()));
  for (const ConstraintSensitivity& c : report.constraints) {
    const bool in_param_unit = params_share_unit && !c.unit.empty() && c.unit == r.param_units[0];
    const double scale = in_param_unit ? r.param_display_scale : 1.0;
    const std::string unit = in_param_unit ? r.param_unit : c.unit;
    std::string active = c.active.empty() ? "inactive" : c.active;
    if (c.kind == "path" && c.active_nodes > 0) active += " at " + std::to_string(c.active_nodes) + " nodes";
    const std::string bounds = "[" + termBound(c.lower, scale) + ", " + termBound(c.upper, scale) + "]";
    char line[320];
    std::snprintf(line, sizeof line, "  %-*s %-8s %10.5g %-6s in %-22s %-18s %+11.4g %s/%s\n", width, label(c).c_str(),
                  c.kind.c_str(), c.value * scale, unit.c_str(), bounds.c_str(), active.c_str(),
                  c.derivative * displayScale(r) / scale, objective.empty() ? "1" : objective.c_str(),
                  perUnit(unit).c_str());
    out << line;
  }
}

// One line per cost (Mayer) term: its weight, its value, their product in the objective.
void printCostTerms(std::ostream& out, const study::SolveReport& report) {
  const study::ProblemIdentity& r = report.problem;
  if (r.cost_terms.empty() || report.mayer_values.size() != static_cast<Eigen::Index>(r.cost_terms.size())) return;
  out << "cost terms    weight * value in " << r.objective_name << " (SI):\n";
  int width = 10;
  for (const study::CostTermIdentity& t : r.cost_terms) width = std::max(width, static_cast<int>(t.name.size()));
  for (size_t i = 0; i < r.cost_terms.size(); ++i) {
    const study::CostTermIdentity& t = r.cost_terms[i];
    const double v = report.mayer_values(static_cast<Eigen::Index>(i));
    char line[200];
    std::snprintf(line, sizeof line, "  %-*s weight %-10.6g value %-12.6g = %-12.6g (--set cost.%s_weight=W)\n", width,
                  t.name.c_str(), t.weight, v, t.weight * v, t.name.c_str());
    out << line;
  }
}

// One line per bound check: the worst crossing relative to its typical magnitude, where.
void printBoundCheck(std::ostream& out, const BoundCheck& b, double sampled_tolerance) {
  const auto line = [&](const char* label, const BoundViolation& v, double tolerance) {
    out << label;
    if (!v.any())
      out << "none crossed";
    else
      out << format("%.2g", v.relative) << " of its typical magnitude (" << v.what << ", " << format("%.3g", v.amount)
          << " out)";
    out << ", tolerance " << format("%.0e", tolerance) << (v.relative > tolerance ? ": EXCEEDED" : "") << "\n";
  };
  line("bounds        at the nodes: ", b.returned_point, BoundCheck::kVariableTolerance);
  line("              between them: ", b.collocation, sampled_tolerance);
  line("              re-simulated: ", b.resimulation, sampled_tolerance);
  out << "              " << (b.passed(sampled_tolerance) ? "PASSED" : "FAILED") << "\n";
}

}  // namespace

void printSummary(std::ostream& out, const study::SolveReport& r) {
  const study::ProblemIdentity& p = r.problem;
  const SolverStats& solver = r.solver;
  out << "problem       " << p.name << " (" << r.options.knots << " knots, " << toString(r.options.transcription)
      << ", " << toString(r.options.formulation) << " parameters, " << toString(r.options.time_steps) << " steps"
      << (r.options.mesh.empty() ? "" : ", non-uniform mesh") << ")\n";
  if (!r.refinement.empty()) {
    out << "refinement    " << r.refinement.size() << " solves, intervals";
    for (const study::RefinementPass& p : r.refinement) out << " " << p.intervals;
    out << ", largest estimate";
    for (const study::RefinementPass& p : r.refinement) out << " " << format("%.2g", p.worst);
    int restarts = 0;
    for (const study::RefinementPass& p : r.refinement) restarts += p.restarted;
    if (restarts > 0) out << ", " << restarts << " solved again from the guess (left the branch)";
    out << "\n";
    for (const study::InputSwitch& w : r.refinement.back().switches)
      out << "switch        " << p.input_names.at(w.input) << " " << format("%.6g", w.from) << " -> "
          << format("%.6g", w.to) << " at t = " << format("%.9g", w.time) << " s (ramp "
          << format("%.3g", w.ramp_end - w.ramp_start) << " s wide)\n";
    for (const study::ConstraintJunction& c : r.refinement.back().junctions)
      out << "junction      " << c.what << (c.entering ? " reaches its bound" : " leaves its bound") << " at t = "
          << format("%.6g", c.time) << " s\n";
  }
  const char* duals = r.start.multipliers_mapped   ? ", with its multipliers carried to this mesh"
                      : r.start.with_multipliers   ? ", with its multipliers"
                      : r.start.multipliers_unused ? ", its multipliers not used (another transcription or layout)"
                                                   : "";
  if (r.start.fell_back)
    out << "start         the warm start" << (r.start.with_multipliers ? " with its multipliers" : "") << " failed (" << statusName(r.start.warm_status) << ", "
        << r.start.warm_iterations << " iterations); solved again from the problem's guess\n";
  else if (r.start.moved)
    out << "start         warm, from a nearby optimum that misses this problem's constraints (larger pushes, "
           "Ipopt's adaptive barrier)" << duals << "\n";
  else if (r.start.near_optimum)
    out << "start         warm, from an earlier optimum (a small barrier parameter)" << duals << "\n";
  else if (r.start.warm)
    out << "start         from the given guess\n";
  out << "status        " << statusName(solver.status) << ": " << solver.message << "\n";
  out << "iterations    " << solver.iterations << " in " << format("%.3f", solver.wall_time) << " s (f "
      << solver.objective_evaluations << ", g " << solver.constraint_evaluations << ", grad "
      << solver.gradient_evaluations << ", jac " << solver.jacobian_evaluations << ", hess "
      << solver.hessian_evaluations << "; " << solver.hessian << " Hessian, " << solver.scaling << " scaling)\n";
  if (!r.hasIterate()) return;
  out << "objective     " << p.objective_name << " = " << objectiveText(p, solver.objective) << "\n";
  printReference(out, r);
  // The duration has a line of its own only where it is not the objective, in seconds.
  if (p.objective_name != "t_f") out << "t_f           " << format("%.6g", r.trajectory.duration()) << " s\n";
  if (r.options.time_steps == TimeSteps::kFree) {
    // Free steps that crowd their bounds are the sign of a transcription exploiting its
    // own discretisation error; the verification below says whether it did.
    const Eigen::VectorXd h = r.trajectory.t.tail(r.trajectory.t.size() - 1) - r.trajectory.t.head(r.trajectory.t.size() - 1);
    out << "steps         " << format("%.3f", h.minCoeff() * 1e3) << " to " << format("%.3f", h.maxCoeff() * 1e3)
        << " ms\n";
  }
  const std::string param_unit = p.param_unit.empty() ? "" : " " + p.param_unit;
  if (r.trajectory.p.size() > 0) {
    out << "params        ";
    for (Eigen::Index i = 0; i < r.trajectory.p.size(); ++i)
      out << (i ? ", " : "") << p.param_names[i] << " = " << format("%.4f", r.trajectory.p(i) * p.param_display_scale)
          << param_unit;
    out << "\n";
    if (r.options.formulation == ParamFormulation::kAugmented)
      out << "param spread  " << format("%.3g", r.param_spread.maxCoeff() * p.param_display_scale) << param_unit
          << " (largest max - min over knots)\n";
  }
  printSensitivities(out, r);
  printConstraints(out, r);
  printCostTerms(out, r);
  if (r.derivatives_at_start) printDerivativeCheck(out, "the start", *r.derivatives_at_start);
  if (r.derivatives_at_solution) printDerivativeCheck(out, "the solution", *r.derivatives_at_solution);
  if (r.verification.max_state_error.size() == 0) return;
  if (!r.residual.per_interval.empty()) {
    size_t worst = 0;
    for (size_t i = 1; i < r.residual.per_interval.size(); ++i)
      if (r.residual.per_interval[i] > r.residual.per_interval[worst]) worst = i;
    out << "residual      max " << format("%.3g", r.residual.max) << " (interval " << worst << "), sum "
        << format("%.3g", r.residual.sum) << " over " << r.residual.per_interval.size() << " intervals; largest defect "
        << format("%.3g", r.max_defect) << "\n";
  }
  out << "verification  " << p.headline_state << " max deviation " << format("%.3g", r.headline_error) << " "
      << p.headline_unit << " (tolerance " << format("%.1g", p.headline_tolerance)
      << "): " << (r.resimulationPassed() ? "PASSED" : "FAILED") << "\n";
  printBoundCheck(out, r.bounds, p.bound_tolerance);
  Eigen::Index worst = 0;
  const double final_max = r.verification.final_state_error.maxCoeff(&worst);
  out << "final knot    largest state deviation " << format("%.3g", final_max) << " (" << p.state_names[worst] << ")\n";
}

std::string whyNotVerified(const study::SolveReport& r) {
  const study::ProblemIdentity& p = r.problem;
  std::string why;
  if (!r.resimulationPassed())
    why = "the re-simulated trajectory deviates from the collocation by more than the problem's tolerance";
  const BoundCheck& b = r.bounds;
  const auto add = [&](const BoundViolation& v, double tolerance, const char* where) {
    if (!(v.relative > tolerance)) return;
    why += (why.empty() ? "" : "; ") + v.what + " is outside its bound" + where + " by " + format("%.3g", v.amount) +
           " (" + format("%.2g", v.relative) + " of its typical magnitude, tolerance " + format("%.0e", tolerance) + ")";
  };
  add(b.returned_point, BoundCheck::kVariableTolerance, "");
  add(b.collocation, p.bound_tolerance, " on the collocation's polynomial");
  add(b.resimulation, p.bound_tolerance, " on the re-simulation");
  return why.empty() ? "the verification failed" : why;
}

}  // namespace coopt::io
