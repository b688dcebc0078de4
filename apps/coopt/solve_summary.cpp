#include "solve_summary.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace coopt {
namespace {

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// One line per figure, a design parameter's in the problem's display units (the bat: ms/g),
// a model constant's per SI unit of the constant.
void printSensitivities(std::ostream& out, const SolutionRecord& r) {
  if (r.sensitivities.empty()) return;
  const std::string objective = r.objective_display_unit.empty() ? r.objective_unit : r.objective_display_unit;
  out << "sensitivity   d" << r.objective_name << "*/d(bound or constant), first order (from the multipliers):\n";
  int width = 10;  // the names' column, as wide as the longest
  for (const ParameterSensitivity& s : r.sensitivities) width = std::max(width, static_cast<int>(s.name.size()));
  for (const ParameterSensitivity& s : r.sensitivities) {
    const bool design = s.kind != "model constant";
    const double scale = design ? r.param_display_scale : 1.0;
    const std::string unit = design && !r.param_unit.empty() ? r.param_unit : s.unit;
    char line[160];
    std::snprintf(line, sizeof line, "  %-*s %-15s %10.5g %-6s %+11.4g %s/%s\n", width, s.name.c_str(), s.kind.c_str(),
                  s.value * scale, unit.c_str(), s.derivative * r.objective_display_scale / scale,
                  objective.empty() ? "1" : objective.c_str(), unit.empty() ? "1" : unit.c_str());
    out << line;
  }
}

}  // namespace

void printSummary(std::ostream& out, const TrajectoryProblem& problem, const SolveOutcome& o) {
  const SolutionRecord& r = o.record;
  out << "problem       " << r.problem << " (" << r.options.knots << " knots, "
      << toString(r.options.transcription) << ", " << toString(r.options.formulation) << " parameters, " << toString(r.options.time_steps)
      << " steps)\n";
  out << "status        " << r.status << ": " << o.solver.message << "\n";
  out << "iterations    " << r.iterations << " in " << format("%.3f", r.wall_time) << " s (f "
      << r.objective_evaluations << ", g " << r.constraint_evaluations << ", grad "
      << r.gradient_evaluations << ", jac " << r.jacobian_evaluations << ", hess "
      << r.hessian_evaluations << "; " << r.hessian_approximation << " Hessian, " << r.scaling
      << " scaling)\n";
  if (r.trajectory.numKnots() == 0) return;
  out << "t_f           " << format("%.3f", r.trajectory.duration() * 1e3) << " ms\n";
  out << "objective     " << format("%.9g", r.objective) << "\n";
  if (r.options.time_steps == TimeSteps::kFree) {
    // Free steps that crowd their bounds are the sign of a transcription exploiting its
    // own discretisation error; the verification below says whether it did.
    const Eigen::VectorXd h = r.trajectory.t.tail(r.trajectory.t.size() - 1) -
                              r.trajectory.t.head(r.trajectory.t.size() - 1);
    out << "steps         " << format("%.3f", h.minCoeff() * 1e3) << " to "
        << format("%.3f", h.maxCoeff() * 1e3) << " ms (bounds " << format("%.3f", problem.min_step * 1e3)
        << " to " << format("%.3f", problem.max_step * 1e3) << " ms)\n";
  }
  out << "params        ";
  for (Eigen::Index i = 0; i < r.trajectory.p.size(); ++i)
    out << (i ? ", " : "") << r.param_names[i] << " = "
        << format("%.4f", r.trajectory.p(i) * problem.param_display_scale) << (problem.param_unit.empty() ? "" : " ")
        << problem.param_unit;
  out << "\n";
  if (r.options.formulation == ParamFormulation::kAugmented)
    out << "param spread  " << format("%.3g", r.param_spread.maxCoeff() * problem.param_display_scale)
        << " " << problem.param_unit << " (largest max - min over knots)\n";
  printSensitivities(out, r);
  if (r.verification.max_state_error.size() == 0) return;
  if (!r.residual.per_interval.empty()) {
    size_t worst = 0;
    for (size_t i = 1; i < r.residual.per_interval.size(); ++i)
      if (r.residual.per_interval[i] > r.residual.per_interval[worst]) worst = i;
    out << "residual      max " << format("%.3g", r.residual.max) << " (interval " << worst << "), sum "
        << format("%.3g", r.residual.sum) << " over " << r.residual.per_interval.size()
        << " intervals; largest defect " << format("%.3g", r.max_defect) << "\n";
  }
  out << "verification  " << r.headline_state << " max deviation "
      << format("%.3g", r.headline_error) << " " << problem.headline_unit << " (tolerance "
      << format("%.1g", r.headline_tolerance) << "): " << (r.verified ? "PASSED" : "FAILED")
      << "\n";
  Eigen::Index worst = 0;
  const double final_max = r.verification.final_state_error.maxCoeff(&worst);
  out << "final knot    largest state deviation " << format("%.3g", final_max) << " ("
      << r.state_names[worst] << ")\n";
}

}  // namespace coopt
