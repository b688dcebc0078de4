// coopt/study/continuation.h: solving a study's points in sequence, each warm-started from
// the last converged point before it, with its trajectory and multipliers (a point that did
// not converge is skipped over, not started from; one that converged but failed its
// verification, say a bound crossed between the knots, is still the nearest optimum).
// Progress and results go to an observer the caller passes: the command line's prints a
// line and writes each point's files; nothing here prints or writes.
//
// Interrupts: once the setup's stop token (SolveOptions::stop) is requested, the running
// point ends with kInterrupted (its row is the last) and no later point starts. A resumed
// study passes the points it finished before (FinishedPoints): they are not solved again,
// and the next point starts from a finished one's saved solution as it did from its report.
#pragma once

#include <functional>
#include <map>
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
  /// A point finished by an earlier run of the study (FinishedPoints), taken as it was.
  virtual void kept(const StudyPoint& /*point*/, const PointResult& /*result*/) {}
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
  void kept(const StudyPoint& point, const PointResult& result) override { next_.kept(point, result); }

 private:
  ContinuationObserver& next_;
};

/// Applies every point's edits once without solving, so an edit that does not apply is
/// found before anything is solved. Throws std::invalid_argument naming the point.
void checkPoints(const SolveSetup& study, const std::vector<StudyPoint>& points);

/// The points an earlier, interrupted run of the study finished: their rows as it wrote them,
/// and the saved solution of a converged one (read when a later point starts from it).
struct FinishedPoints {
  std::map<int, PointResult> rows;  ///< by point index
  std::function<WarmPoint(int index)> solution;
};

/// Solves `points` in order. The first starts from `start` (the solution of point
/// `start_index`), or from the setup's own start when null. Throws std::invalid_argument if
/// Ipopt refuses an option (bad input, the same for every point, found on the first).
/// Interrupted, it returns the rows up to the interrupted point's (see the file comment).
std::vector<PointResult> solveInSequence(const SolveSetup& study, const std::vector<StudyPoint>& points,
                                         const WarmPoint* start, int start_index, ContinuationObserver& observer,
                                         const FinishedPoints& finished = {});

/// True unless every point has a row that ended by itself (none interrupted or missing).
bool interrupted(const std::vector<StudyPoint>& points, const std::vector<PointResult>& results);

/// The status of a whole study as an exit status: 0 if every point is verified, 1 if any
/// solve failed, else 3 if any failed its verification.
int studyExitCode(const std::vector<PointResult>& points);

}  // namespace coopt::study
