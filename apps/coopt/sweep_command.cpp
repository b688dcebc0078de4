#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "continuation.h"
#include "study_jobs.h"
#include "exit_code.h"
#include "plot_runner.h"
#include "study_commands.h"
#include "study_table.h"

namespace coopt {
namespace {

std::string display(double si, const TrajectoryProblem& problem) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", si * problem.param_display_scale);
  return std::string(buf) + (problem.param_unit.empty() ? "" : " " + problem.param_unit);
}

}  // namespace

int runSweep(const ProblemRegistry& registry, const SolveArgs& study, const SweepSpec& spec, const std::string& emit_jobs) {
  std::vector<StudyPoint> points;
  TrajectoryProblem problem;
  try {
    problem = prepareSolve(registry, study).problem;
    points = sweepPoints(problem, spec);
    checkPoints(registry, study, points);
  } catch (const std::invalid_argument& e) {
    std::cerr << "coopt: " << e.what() << "\n";
    return kBadInput;
  }
  if (!emit_jobs.empty()) {
    SolveArgs anywhere = study;  // jobs may run in another folder: absolute output folders
    anywhere.out = std::filesystem::absolute(study.out).lexically_normal().string();
    try {
      writeJobList(sweepJobs(anywhere, spec, points), emit_jobs);
    } catch (const std::runtime_error& e) {
      std::cerr << "coopt: " << e.what() << "\n";
      return kBadInput;
    }
    printHowToRunJobs(std::cout, emit_jobs, points.size(), anywhere.out);
    return kSolved;
  }
  std::cout << "sweep " << problem.name << ": " << spec.param << " (" << toString(spec.mode) << ") from "
            << display(spec.from, problem) << " to " << display(spec.to, problem) << " in " << points.size()
            << " points\n";
  std::vector<PointResult> results;
  try {
    results = solveInSequence(
        registry, study, points, study.out, nullptr, -1,
        [&](const StudyPoint&, const SolveOutcome& o, PointResult& r) {
          if (r.converged) r.sensitivity = sweptSensitivity(spec, o.record.sensitivities);
        },
        [&](const StudyPoint& point) { return spec.param + " = " + display(point.value, problem); });
  } catch (const std::exception& e) {  // bad input, or a point's files that cannot be written
    std::cerr << "coopt: " << e.what() << "\n";
    return kBadInput;
  }
  // Each earlier point's solution is feasible for a later, looser point, so a later
  // optimum worse than the best before it is a worse local optimum, not the design's cost:
  // say so (the table keeps what the solver found).
  const PointResult* best = nullptr;
  for (size_t i = 0; eachPointLooser(spec) && i < results.size(); ++i) {
    const PointResult& now = results[i];
    if (!now.verified) continue;
    if (best && now.objective > best->objective + 1e-6 * std::abs(best->objective))
      std::cerr << "coopt: point " << now.index << " (" << display(now.value, problem) << ") is worse than point "
                << best->index << " though its bound is looser: a worse local optimum\n";
    if (!best || now.objective < best->objective) best = &now;
  }
  try {
    writeSweepTable(study.out + "/sweep.csv", studyColumns(problem), spec, results);
  } catch (const std::runtime_error& e) {
    std::cerr << "coopt: " << e.what() << "\n";
    return kBadInput;
  }
  std::cout << "wrote         " << study.out << "/sweep.csv and " << study.out << "/points/\n";
  const int status = studyExitCode(results);
  if (runStudyPlot("sweep", study.out) != 0) {
    std::cerr << "coopt: " << study.out << "/sweep.csv is written, but its figure could not be made\n";
    return status == kSolved ? kPlotFailed : status;  // a failed point says more than a missing figure
  }
  if (status != kSolved) std::cerr << "coopt: not every point of the sweep was solved and verified (see sweep.csv)\n";
  return status;
}

}  // namespace coopt
