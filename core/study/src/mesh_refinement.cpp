#include "coopt/study/mesh_refinement.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <optional>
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

// A warm pass solved again from the guesses when it left the branch (study::solve itself
// falls back when it fails); the lower converged objective is kept.
ProgramReport solvePass(const CoDesignProblem& pass, const SolveOptions& options, const ProgramStart* start,
                        const RefinementOptions& refine, double previous_objective, double& wall_time, bool& restarted) {
  ProgramReport report = solve(pass, options, start);
  wall_time = report.solver.wall_time + report.start.warm_wall_time;
  restarted = report.start.fell_back;
  if (!start || report.start.fell_back) return report;
  const double move = std::abs(report.solver.objective - previous_objective);
  if (report.solver.converged() && move <= refine.branch_jump * std::max(std::abs(previous_objective), 1e-12))
    return report;
  if (report.solver.status == SolverStatus::kInterrupted) return report;
  ProgramReport again = solve(pass, options, nullptr);
  restarted = true;
  wall_time += again.solver.wall_time;
  if (again.solver.converged() && (!report.solver.converged() || again.solver.objective < report.solver.objective))
    return again;
  return report;
}

// A task's record of a pass, and the knots its switches and junctions ask for.
RefinementPass recordOf(const TrajectoryProblem& problem, const SolveReport& report, const RefinementOptions& options) {
  RefinementPass record;
  record.tolerance = options.tolerance;
  record.intervals = report.options.knots - 1;
  record.worst = report.residual.max;
  record.sum = report.residual.sum;
  record.headline_error = report.headline_error;
  record.objective = report.solver.objective;
  record.iterations = report.solver.iterations;
  record.status = report.solver.status;
  if (report.hasIterate() && (options.place_switch_knots || options.place_junction_knots)) {
    const CollocatedTrajectory solution(problem.plant, report.options.transcription, report.trajectory);
    if (options.place_switch_knots)
      record.switches = bangBangSwitches(solution, problem.input_bounds, options.switch_detection);
    if (options.place_junction_knots)
      record.junctions = constraintJunctions(solution, problem, options.junction_detection);
  }
  return record;
}

// The task's next mesh from its pass: split where the estimate is high, knots at its
// junctions and switches.
std::vector<double> nextMesh(const CollocationOptions& c, const SolveReport& report, const RefinementPass& record,
                             const RefinementOptions& options) {
  const double duration = report.trajectory.duration();
  std::vector<double> next = refinedMesh(c.mesh.empty() ? uniformMesh(c.knots) : c.mesh, report.residual.per_interval,
                                         options.tolerance, residualOrder(c.transcription), options.max_split);
  std::vector<KnotTarget> targets = junctionTargets(record.junctions, options.junction_shrink);
  for (const KnotTarget& t : switchTargets(record.switches, duration, options.tolerance, options.switch_shrink))
    targets.push_back(t);  // last: a switch's bracket wins over a junction's near it
  return meshWithKnotsAt(next, targets, duration);
}

bool taskMet(const SolveReport& report, const RefinementPass& record, double tolerance) {
  return report.residual.max <= tolerance && switchesResolved(record.switches, report.trajectory.duration(), tolerance);
}

}  // namespace

ProgramReport refineMesh(const CoDesignProblem& problem, const SolveOptions& options, const RefinementOptions& refine) {
  if (!(refine.tolerance > 0.0) || !std::isfinite(refine.tolerance))
    throw std::invalid_argument("the refinement tolerance must be a positive number (got " +
                                std::to_string(refine.tolerance) + ")");
  if (refine.max_passes < 1 || refine.max_intervals < 1 || refine.max_split < 2)
    throw std::invalid_argument("the refinement limits must be at least 1 pass, 1 interval and a split in 2");
  // Each task's mesh is its own: its first is the options' or its defaults' (uniform if none).
  CoDesignProblem pass = problem;
  for (Task& task : pass.tasks) {
    CollocationOptions c = collocationOf(task.problem, options);
    c.knots = meshKnots(c, task.problem.defaults.knots);  // a problem's defaults name their knots
    task.problem.defaults = c;
  }
  SolveOptions pass_options = options;
  pass_options.collocation.reset();
  std::vector<std::vector<RefinementPass>> passes(problem.tasks.size());
  ProgramReport report;
  std::optional<ProgramStart> start;
  double previous_objective = 0.0;
  for (int n = 1;; ++n) {
    double wall_time = 0.0;
    bool restarted = false;
    report = solvePass(pass, pass_options, start ? &*start : nullptr, refine, previous_objective, wall_time, restarted);
    previous_objective = report.solver.objective;
    bool met = true;
    std::vector<RefinementPass> records;
    for (size_t k = 0; k < report.tasks.size(); ++k) {
      RefinementPass record = recordOf(problem.tasks[k].problem, report.tasks[k].report, refine);
      record.warm_started = start.has_value();
      record.wall_time = wall_time;
      record.restarted = restarted;
      record.iterations = report.solver.iterations;
      met = met && taskMet(report.tasks[k].report, record, refine.tolerance);
      records.push_back(record);
      passes[k].push_back(record);
    }
    if (!report.solver.converged() || n >= refine.max_passes || met) break;
    std::vector<std::vector<double>> meshes;
    bool too_many = false;
    for (size_t k = 0; k < report.tasks.size(); ++k) {
      const CollocationOptions& c = pass.tasks[k].problem.defaults;
      meshes.push_back(taskMet(report.tasks[k].report, records[k], refine.tolerance)
                           ? (c.mesh.empty() ? uniformMesh(c.knots) : c.mesh)
                           : nextMesh(c, report.tasks[k].report, records[k], refine));
      too_many = too_many || static_cast<int>(meshes.back().size()) - 1 > refine.max_intervals;
    }
    if (too_many) break;
    start = ProgramStart{};  // each task from its solution, with its multipliers carried to its new mesh
    for (size_t k = 0; k < report.tasks.size(); ++k) {
      pass.tasks[k].problem.defaults.knots = static_cast<int>(meshes[k].size());
      pass.tasks[k].problem.defaults.mesh = std::move(meshes[k]);
      start->tasks.push_back({report.tasks[k].report.trajectory, report.tasks[k].report.multipliers});
    }
    for (const LinkCheck& l : report.links) start->link_multipliers.push_back(l.multipliers);
  }
  for (size_t k = 0; k < report.tasks.size(); ++k) report.tasks[k].report.refinement = std::move(passes[k]);
  return report;
}

SolveReport refineMesh(const SolveSetup& setup, const RefinementOptions& options) {
  ProgramReport program = refineMesh(onePhase(setup.problem), setup.options, options);
  SolveReport r = std::move(program.tasks.front().report);
  r.start = program.start;
  r.derivatives_at_start = std::move(program.derivatives_at_start);
  r.derivatives_at_solution = std::move(program.derivatives_at_solution);
  return r;
}

}  // namespace coopt::study
