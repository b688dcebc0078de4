#include "task_options.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "coopt/io/settings.h"
#include "coopt/io/task_settings.h"
#include "coopt/io/solve_request.h"
#include "coopt/ipopt_options.h"
#include "coopt/study/mesh_refinement.h"

namespace coopt {

namespace {

// The first option of `a` a problem of several tasks does not take; empty if none.
std::string unsupported(const SolveArgs& a) {
  if (!a.config.empty()) return "--config";
  if (a.knots || !a.transcription.empty() || !a.formulation.empty() || !a.time_steps.empty() || !a.quadrature.empty())
    return "the collocation options (--set KEY=VALUE sets them: knots, transcription, ...)";
  if (!a.init_document.empty()) return "a warm start given as a document";
  if (!a.mesh_file.empty() || !a.mesh.empty()) return "meshes (--refine refines each task's own)";
  if (a.bound_midpoints || a.check_derivatives) return "--bound-midpoints and --check-derivatives";
  return "";
}

}  // namespace

study::ProgramReport solveOrRefine(const CoDesignProblem& problem, const study::SolveOptions& options,
                                   const study::ProgramStart* start, const SolveArgs& a) {
  if (a.refine <= 0.0) return study::solve(problem, options, start);
  if (start) throw std::invalid_argument("--init with --refine: not supported for a problem of several tasks yet");  // prepareTasks refuses it first
  return study::refineMesh(problem, options, io::refinementOf(a));
}

std::string refinementShortfall(const study::ProgramReport& r, double tolerance) {
  for (const study::TaskReport& t : r.tasks)
    if (study::stoppedShort(t.report, tolerance)) return "task " + t.name + ": " + study::shortfall(t.report, tolerance);
  return "";
}

std::string refinementNote(const study::ProgramReport& r) {
  std::string text;
  for (const study::TaskReport& t : r.tasks) {
    const std::vector<study::RefinementPass>& passes = t.report.refinement;
    if (passes.empty()) continue;
    char line[160];
    std::snprintf(line, sizeof line, "  %-10s refined: %zu solves, intervals %d to %d, largest estimate %.2g\n",
                  t.name.c_str(), passes.size(), passes.front().intervals, passes.back().intervals, passes.back().worst);
    text += line;
  }
  return text;
}

std::string startNote(const study::ProgramReport& report) {
  const study::StartRecord& start = report.start;
  if (!report.tasks.empty() && report.tasks.front().report.refinement.size() > 1)
    return " (the refinement's last solve, from the one before)";
  if (start.fell_back) return " (the saved start failed: solved again from the guesses)";
  if (!start.warm) return "";
  return start.with_multipliers ? " (from the saved solution and its multipliers)" : " (from the saved solution)";
}

void prepareTasks(const MultiTaskEntry& entry, const SolveArgs& a, CoDesignProblem& problem,
                  study::SolveOptions& options) {
  if (const std::string what = unsupported(a); !what.empty())
    throw std::invalid_argument(entry.name + " is a problem of several tasks: not supported for it yet: " + what +
                                "; it takes --set KEY=VALUE for every task and --set task.NAME.KEY=VALUE for one");
  problem = entry.make();
  options = {};  // collocation unset: each task's own defaults, --set's edits among them
  options.ipopt = a.ipopt;
  options.threads = a.threads;
  options.stop = a.stop;
  validate(problem);
  if (a.refine < 0.0 || !std::isfinite(a.refine))
    throw std::invalid_argument("--refine " + std::to_string(a.refine) + ": the tolerance must be a positive number");
  if (a.refine > 0.0 && (a.refine_max_passes < 1 || a.refine_max_intervals < 1))
    throw std::invalid_argument("--refine-max-iter and --refine-max-intervals must be at least 1");
  if (a.refine > 0.0 && !a.init.empty())
    throw std::invalid_argument(entry.name + " is a problem of several tasks: not supported for it yet: --init with --refine");
  std::vector<io::Setting> settings;
  for (const std::string& text : a.set) settings.push_back(io::parseSetting(text));
  io::applyTaskSettings(settings, problem, options);
  for (const std::string& r : a.raw) options.ipopt.raw.push_back(parseRawOption(r));  // after --set, as prepareSolve
}

}  // namespace coopt
