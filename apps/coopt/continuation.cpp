#include "continuation.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace coopt {

void checkPoints(const ProblemRegistry& registry, const SolveArgs& study, const std::vector<StudyPoint>& points) {
  for (const StudyPoint& point : points) {
    SolveArgs a = study;
    a.set.insert(a.set.end(), point.settings.begin(), point.settings.end());
    try {
      prepareSolve(registry, a);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("point " + std::to_string(point.index) + ": " + e.what());
    }
  }
}

void writePointFiles(const SolveOutcome& outcome, const std::string& dir) {
  const SolutionRecord& record = outcome.record;
  // A failed solve is verified too (to say how far it is from the physics), so both count.
  if (isSuccess(outcome.solver.status) && record.verified) {
    writeSolutionFiles(record, dir);
    return;
  }
  // The folder must not say more than the table: a result from an earlier run goes.
  std::error_code ec;
  std::filesystem::remove(dir + "/solution.json", ec);
  std::filesystem::remove(dir + "/trajectory.csv", ec);
  if (record.trajectory.numKnots() > 0) writeFailedSolution(record, dir);
}

std::vector<PointResult> solveInSequence(const ProblemRegistry& registry, const SolveArgs& study,
                                         const std::vector<StudyPoint>& points, const std::string& directory,
                                         const Trajectory* start, int start_index, const PointObserver& observe,
                                         const std::function<std::string(const StudyPoint&)>& describe) {
  std::vector<PointResult> results;
  Trajectory last_verified;
  int last_index = start ? start_index : -1;
  if (start) last_verified = *start;
  for (const StudyPoint& point : points) {
    SolveOutcome outcome;
    PointResult result;
    try {
      outcome = solvePoint(registry, study, point, last_index >= 0 ? &last_verified : nullptr);
      if (outcome.solver.status == SolverStatus::kInvalidOption) throw std::invalid_argument(outcome.solver.message);
      result = pointResult(point, outcome, last_index);
    } catch (const std::invalid_argument& e) {
      if (outcome.solver.status == SolverStatus::kInvalidOption) throw;
      // A warm start the dynamics cannot evaluate, say: this point fails, the study goes on.
      std::cerr << "coopt: point " << point.index << ": " << e.what() << "\n";
      result.index = point.index;
      result.value = point.value;
      result.status = "Not_Solved";
      result.warm_from = last_index;
    }
    if (observe) observe(point, outcome, result);
    std::cout << pointLine(result, describe(point)) << std::endl;
    if (result.converged || outcome.record.trajectory.numKnots() > 0)
      writePointFiles(outcome, pointDirectory(directory, point.index));
    if (result.verified) {
      last_verified = outcome.record.trajectory;
      last_index = point.index;
    }
    results.push_back(result);
  }
  return results;
}

std::string pointLine(const PointResult& r, const std::string& what) {
  char line[200];
  std::snprintf(line, sizeof line, "%3d  %-28s  %-22s  J = %-12.7g  %4d it  %6.2f s  %s", r.index, what.c_str(),
                r.status.c_str(), r.objective, r.iterations, r.wall_time, r.verified ? "verified" : "NOT verified");
  return line + (r.warm_from >= 0 ? "  (from " + std::to_string(r.warm_from) + ")" : std::string());
}

int studyExitCode(const std::vector<PointResult>& points) {
  int code = 0;
  for (const PointResult& p : points) {
    if (!p.converged) return 1;
    if (!p.verified) code = 3;
  }
  return code;
}

}  // namespace coopt
