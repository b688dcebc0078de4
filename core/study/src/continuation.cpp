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
                                         const WarmPoint* start, int start_index, ContinuationObserver& observer,
                                         const FinishedPoints& finished) {
  std::vector<PointResult> results;
  WarmPoint last_converged;
  int last_index = start ? start_index : -1;
  bool loaded = true;  // last_converged holds point last_index's solution (else it is still on disk)
  if (start) last_converged = *start;
  for (const StudyPoint& point : points) {
    const auto done = finished.rows.find(point.index);
    if (done != finished.rows.end()) {
      observer.kept(point, done->second);
      if (done->second.converged()) {
        last_index = point.index;
        loaded = false;
      }
      results.push_back(done->second);
      continue;
    }
    if (study.options.stop.stopRequested()) break;
    if (!loaded) {
      last_converged = finished.solution(last_index);
      loaded = true;
    }
    PointResult result;
    SolveReport report;
    try {
      report = solve(pointSetup(study, point, last_index >= 0 ? &last_converged : nullptr));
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
    // Verified or not, a converged point is the optimum nearest the next: on the bat's sweep
    // of alpha_m most points converge but cross a bound between the knots, and starting
    // each from the last verified one (the first) took 18 to 52 iterations a point.
    if (result.converged()) {
      last_converged = {report.trajectory, report.multipliers};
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
