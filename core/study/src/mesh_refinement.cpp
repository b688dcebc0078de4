#include "coopt/study/mesh_refinement.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace coopt::study {

int residualOrder(Transcription t) {
  switch (t) {
    case Transcription::kTrapezoid: return 2;
    case Transcription::kHermiteSimpson: return 4;
    case Transcription::kLobatto3: return 4;
    case Transcription::kLobatto4: return 5;
    case Transcription::kLobatto5: return 6;
  }
  return 2;
}

std::vector<double> uniformMesh(int knots) {
  std::vector<double> mesh(knots);
  for (int k = 0; k < knots; ++k) mesh[k] = static_cast<double>(k) / (knots - 1);
  mesh.back() = 1.0;
  return mesh;
}

std::vector<double> refinedMesh(const std::vector<double>& mesh, const std::vector<double>& errors, double tolerance,
                                int order, int max_split) {
  if (errors.size() + 1 != mesh.size())
    throw std::invalid_argument("refinedMesh: " + std::to_string(errors.size()) + " errors for " +
                                std::to_string(mesh.size() - 1) + " intervals");
  std::vector<double> next{mesh.front()};
  for (size_t i = 0; i + 1 < mesh.size(); ++i) {
    int parts = 1;
    if (!(errors[i] <= tolerance))  // NaN splits as far as allowed
      parts = std::isfinite(errors[i])
                  ? static_cast<int>(std::ceil(std::pow(errors[i] / tolerance, 1.0 / order) - 1e-12))
                  : max_split;
    parts = std::clamp(parts, 1, max_split);
    const double a = mesh[i], b = mesh[i + 1];
    for (int j = 1; j < parts; ++j) next.push_back(a + (b - a) * j / parts);
    next.push_back(b);
  }
  return next;
}

std::vector<KnotTarget> switchTargets(const std::vector<InputSwitch>& switches, double duration, double tolerance,
                                      double shrink) {
  std::vector<KnotTarget> targets;
  for (const InputSwitch& w : switches)
    targets.push_back({w.time, std::max(shrink * (w.ramp_end - w.ramp_start), 0.25 * std::sqrt(tolerance) * duration)});
  return targets;
}

std::vector<KnotTarget> junctionTargets(const std::vector<ConstraintJunction>& junctions, double shrink) {
  std::vector<KnotTarget> targets;
  for (const ConstraintJunction& j : junctions) targets.push_back({j.time, shrink * (j.bracket_end - j.bracket_start)});
  return targets;
}

std::vector<double> meshWithKnotsAt(const std::vector<double>& mesh, const std::vector<KnotTarget>& targets,
                                    double duration) {
  std::vector<double> next = mesh;
  for (const KnotTarget& target : targets) {
    const double s = target.time / duration, d = target.half_width / duration;
    if (!(d > 0.0 && s - d > 0.0 && s + d < 1.0)) continue;  // too near an end to bracket
    // Knots within 1.5 d go too: an earlier bracket of the same width a little off would
    // leave slivers beside the new one.
    next.erase(std::remove_if(next.begin(), next.end(),
                              [&](double k) { return k > s - 1.5 * d && k < s + 1.5 * d && k > 0.0 && k < 1.0; }),
               next.end());
    for (const double k : {s - d, s, s + d})
      if (std::none_of(next.begin(), next.end(), [&](double m) { return std::abs(m - k) < 1e-3 * d; }))
        next.push_back(k);
    std::sort(next.begin(), next.end());
  }
  return next;
}

bool switchesResolved(const std::vector<InputSwitch>& switches, double duration, double tolerance) {
  return std::all_of(switches.begin(), switches.end(), [&](const InputSwitch& w) {
    return w.ramp_end - w.ramp_start <= std::sqrt(tolerance) * duration;
  });
}

bool meetsTolerance(const SolveReport& report, double tolerance) {
  const std::vector<double>& e = report.residual.per_interval;
  return !e.empty() && std::all_of(e.begin(), e.end(), [&](double v) { return v <= tolerance; }) &&
         (report.refinement.empty() ||
          switchesResolved(report.refinement.back().switches, report.trajectory.duration(), tolerance));
}

bool stoppedShort(const SolveReport& report, double tolerance) {
  return tolerance > 0.0 && report.solver.converged() && !meetsTolerance(report, tolerance);
}

std::string shortfall(const SolveReport& report, double tolerance) {
  char text[256];
  std::snprintf(text, sizeof text, "the refinement stopped at its limit (%zu solves, %d intervals) with ",
                report.refinement.size(), report.options.knots - 1);
  std::string out = text;
  if (!(report.residual.max <= tolerance)) {
    std::snprintf(text, sizeof text, "the largest estimate %g above %g", report.residual.max, tolerance);
    return out + text;
  }
  const double duration = report.trajectory.duration(), width = std::sqrt(tolerance) * duration;
  for (const InputSwitch& w : report.refinement.empty() ? std::vector<InputSwitch>{} : report.refinement.back().switches)
    if (w.ramp_end - w.ramp_start > width) {
      std::snprintf(text, sizeof text, "the switch of %s at t = %.6g s still ramping over %g s, above sqrt(%g) t_f = %g s",
                    report.problem.input_names.at(w.input).c_str(), w.time, w.ramp_end - w.ramp_start, tolerance,
                    width);
      return out + text;
    }
  return out + "every estimate within the tolerance";
}

namespace {

// A warm pass solved again from the guess when it left the branch (study::solve itself
// falls back when it fails); the lower converged objective is kept.
SolveReport solvePass(const SolveSetup& pass, const RefinementOptions& options, double previous_objective,
                      RefinementPass& record) {
  SolveReport report = solve(pass);
  record.wall_time = report.solver.wall_time + report.start.warm_wall_time;
  record.restarted = report.start.fell_back;
  if (!record.warm_started || report.start.fell_back) return report;
  const double move = std::abs(report.solver.objective - previous_objective);
  if (report.solver.converged() && move <= options.branch_jump * std::max(std::abs(previous_objective), 1e-12))
    return report;
  if (report.solver.status == SolverStatus::kInterrupted) return report;
  SolveSetup cold = pass;
  cold.options.warm_start.reset();
  cold.options.warm_multipliers.reset();
  SolveReport again = solve(cold);
  record.restarted = true;
  record.wall_time += again.solver.wall_time;
  if (again.solver.converged() && (!report.solver.converged() || again.solver.objective < report.solver.objective))
    return again;
  return report;
}

}  // namespace

SolveReport refineMesh(const SolveSetup& setup, const RefinementOptions& options) {
  if (!(options.tolerance > 0.0) || !std::isfinite(options.tolerance))
    throw std::invalid_argument("the refinement tolerance must be a positive number (got " +
                                std::to_string(options.tolerance) + ")");
  if (options.max_passes < 1 || options.max_intervals < 1 || options.max_split < 2)
    throw std::invalid_argument("the refinement limits must be at least 1 pass, 1 interval and a split in 2");
  CollocationOptions c = collocationOf(setup.problem, setup.options);
  const int knots = meshKnots(c, setup.problem.defaults.knots);  // the first pass: the setup's mesh, uniform if none
  c.knots = c.mesh.empty() ? knots : 0;
  std::vector<RefinementPass> passes;
  SolveReport report;
  SolveSetup pass = setup;
  while (true) {
    pass.options.collocation = c;
    RefinementPass record;
    record.tolerance = options.tolerance;
    record.warm_started = !passes.empty();
    report = solvePass(pass, options, passes.empty() ? 0.0 : passes.back().objective, record);
    record.intervals = report.options.knots - 1;
    record.worst = report.residual.max;
    record.sum = report.residual.sum;
    record.headline_error = report.headline_error;
    record.objective = report.solver.objective;
    record.iterations = report.solver.iterations;
    record.status = report.solver.status;
    if (report.hasIterate() && (options.place_switch_knots || options.place_junction_knots)) {
      const CollocatedTrajectory solution(setup.problem.plant, report.options.transcription, report.trajectory);
      if (options.place_switch_knots)
        record.switches = bangBangSwitches(solution, setup.problem.input_bounds, options.switch_detection);
      if (options.place_junction_knots)
        record.junctions = constraintJunctions(solution, setup.problem, options.junction_detection);
    }
    passes.push_back(record);
    const double duration = report.trajectory.duration();
    if (!report.solver.converged() || static_cast<int>(passes.size()) >= options.max_passes) break;
    const bool residual_met = report.residual.max <= options.tolerance;
    if (residual_met && switchesResolved(record.switches, duration, options.tolerance)) break;
    std::vector<double> next = refinedMesh(c.mesh.empty() ? uniformMesh(c.knots) : c.mesh, report.residual.per_interval,
                                           options.tolerance, residualOrder(c.transcription), options.max_split);
    std::vector<KnotTarget> targets = junctionTargets(record.junctions, options.junction_shrink);
    for (const KnotTarget& t : switchTargets(record.switches, duration, options.tolerance, options.switch_shrink))
      targets.push_back(t);  // last: a switch's bracket wins over a junction's near it
    next = meshWithKnotsAt(next, targets, duration);
    if (static_cast<int>(next.size()) - 1 > options.max_intervals) break;
    c.mesh = std::move(next);
    c.knots = 0;
    pass = setup;
    pass.options.warm_start = report.trajectory;  // resampled onto the new mesh
    pass.options.warm_start_kind = WarmStartKind::kNearbyOptimum;
    pass.options.warm_multipliers = report.multipliers;  // of the mesh before: carried to this one
  }
  report.refinement = std::move(passes);
  return report;
}

}  // namespace coopt::study
