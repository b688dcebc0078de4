#include "coopt/study/continuation.h"

#include <stdexcept>

namespace coopt::study {

void checkPoints(const SolveSetup& study, const std::vector<StudyPoint>& points) {
  for (const StudyPoint& point : points) {
    try {
      pointSetup(study, point, nullptr);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("point " + std::to_string(point.index) + ": " + e.what());
    }
  }
}

std::vector<PointResult> solveInSequence(const SolveSetup& study, const std::vector<StudyPoint>& points,
                                         const Trajectory* start, int start_index, ContinuationObserver& observer,
                                         const FinishedPoints& finished) {
  std::vector<PointResult> results;
  Trajectory last_verified;
  int last_index = start ? start_index : -1;
  bool loaded = true;  // last_verified holds point last_index's solution (else it is still on disk)
  if (start) last_verified = *start;
  for (const StudyPoint& point : points) {
    const auto done = finished.rows.find(point.index);
    if (done != finished.rows.end()) {
      observer.kept(point, done->second);
      if (done->second.verified()) {
        last_index = point.index;
        loaded = false;
      }
      results.push_back(done->second);
      continue;
    }
    if (study.options.stop.stopRequested()) break;
    if (!loaded) {
      last_verified = finished.solution(last_index);
      loaded = true;
    }
    PointResult result;
    SolveReport report;
    try {
      report = solve(pointSetup(study, point, last_index >= 0 ? &last_verified : nullptr));
    } catch (const std::invalid_argument& e) {
      // A warm start the dynamics cannot evaluate, say: this point fails, the study goes on.
      result.index = point.index;
      result.value = point.value;
      result.warm_from = last_index;
      result.run.solver.status = SolverStatus::kNotSolved;
      result.run.solver.message = e.what();
      result.run.solver.objective = PointResult::kNaN;
      observer.refused(point, e.what(), result);
      results.push_back(result);
      continue;
    }
    // An option Ipopt refuses is the same for every point: bad input for the whole study.
    if (report.solver.status == SolverStatus::kInvalidOption) throw std::invalid_argument(report.solver.message);
    result = pointResult(point, report, last_index);
    observer.solved(point, report, result);
    if (result.verified()) {
      last_verified = report.trajectory;
      last_index = point.index;
    }
    results.push_back(result);
    if (report.solver.status == SolverStatus::kInterrupted) break;
  }
  return results;
}

bool interrupted(const std::vector<StudyPoint>& points, const std::vector<PointResult>& results) {
  if (results.size() < points.size()) return true;
  for (const PointResult& r : results)
    if (r.run.solver.status == SolverStatus::kInterrupted) return true;
  return false;
}

int studyExitCode(const std::vector<PointResult>& points) {
  int code = 0;
  for (const PointResult& p : points) {
    if (!p.converged()) return 1;
    if (!p.verified()) code = 3;
  }
  return code;
}

}  // namespace coopt::study
