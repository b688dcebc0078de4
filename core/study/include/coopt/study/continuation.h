// coopt/study/continuation.h: solving a study's points in sequence, each warm-started from
// the last verified point before it (a failed point is skipped over, not started from).
// Progress and results go to an observer the caller passes: the command line's prints a
// line and writes each point's files; nothing here prints or writes.
#pragma once

#include <string>
#include <vector>

#include "coopt/study/study_point.h"

namespace coopt::study {

class ContinuationObserver {
 public:
  virtual ~ContinuationObserver() = default;
  /// After each point's solve, before the next starts; may fill more of `result` (a Pareto
  /// point's F2, a sweep's sensitivity) from the report.
  virtual void solved(const StudyPoint& /*point*/, const SolveReport& /*report*/, PointResult& /*result*/) {}
  /// A point that could not be solved at all (a warm start the dynamics cannot evaluate):
  /// the study goes on; `result` is its Not_Solved row.
  virtual void refused(const StudyPoint& /*point*/, const std::string& /*why*/, PointResult& /*result*/) {}
};

/// An observer that hands everything on to another: a study that adds to each row (a
/// sweep's sensitivity, a front's F2) overrides solved() and calls it.
class ForwardingObserver : public ContinuationObserver {
 public:
  explicit ForwardingObserver(ContinuationObserver& next) : next_(next) {}
  void solved(const StudyPoint& point, const SolveReport& report, PointResult& result) override {
    next_.solved(point, report, result);
  }
  void refused(const StudyPoint& point, const std::string& why, PointResult& result) override {
    next_.refused(point, why, result);
  }

 private:
  ContinuationObserver& next_;
};

/// Applies every point's edits once without solving, so an edit that does not apply is
/// found before anything is solved. Throws std::invalid_argument naming the point.
void checkPoints(const SolveSetup& study, const std::vector<StudyPoint>& points);

/// Solves `points` in order. The first starts from `start` (the solution of point
/// `start_index`), or from the setup's own start when null. Throws std::invalid_argument if
/// Ipopt refuses an option (bad input, the same for every point, found on the first).
std::vector<PointResult> solveInSequence(const SolveSetup& study, const std::vector<StudyPoint>& points,
                                         const Trajectory* start, int start_index, ContinuationObserver& observer);

/// The status of a whole study as an exit status: 0 if every point is verified, 1 if any
/// solve failed, else 3 if any failed its verification.
int studyExitCode(const std::vector<PointResult>& points);

}  // namespace coopt::study
