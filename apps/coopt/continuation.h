// continuation.h: solving a study's points in sequence, each warm-started from the last
// verified point before it (a failed point is skipped over, not started from), each
// point's files written to DIR/points/NNN as it is solved.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "study_point.h"

namespace coopt {

/// Called with each point and its outcome, to read more from the record than PointResult
/// holds (a Pareto point's F2, say); the outcome's record is empty if the point threw.
using PointObserver = std::function<void(const StudyPoint&, const SolveOutcome&, PointResult&)>;

/// Prepares every point once without solving, so a setting that does not apply is found
/// before anything is solved or written. Throws std::invalid_argument naming the point.
void checkPoints(const ProblemRegistry& registry, const SolveArgs& study, const std::vector<StudyPoint>& points);

/// Solves `points` in order. The first starts from `start` (the solution of point
/// `start_index`), or from the guess (or --init) when null. Prints a line per point to
/// stdout. Throws std::invalid_argument if Ipopt refuses an option (that is bad input,
/// the same for every point, found on the first).
std::vector<PointResult> solveInSequence(const ProblemRegistry& registry, const SolveArgs& study,
                                         const std::vector<StudyPoint>& points, const std::string& directory,
                                         const Trajectory* start, int start_index, const PointObserver& observe,
                                         const std::function<std::string(const StudyPoint&)>& describe);

/// Writes a point's files: solution.json and trajectory.csv when it converged and is
/// verified, else its last point as failed.json (and no stale solution.json from an earlier
/// run beside it).
void writePointFiles(const SolveOutcome& outcome, const std::string& point_directory);

/// The line printed for a solved point: index, what it is, status, J, iterations, time.
std::string pointLine(const PointResult& result, const std::string& what);

/// The status of a whole study: 0 if every point is verified, 1 if any solve failed,
/// else 3 if any failed its verification.
int studyExitCode(const std::vector<PointResult>& points);

}  // namespace coopt
