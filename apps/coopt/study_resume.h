// study_resume.h: what `coopt sweep --resume DIR` and `coopt pareto --resume DIR` read back:
// the points an interrupted run finished, from their DIR/points/NNN/outcome.json (written
// by PointPrinter, point_files.h) and, for a verified one, its solution.json to start the
// next point from. Both hold every number exactly (JSON's shortest round-trip text), so
// the resumed study's rows and warm starts are those of an uninterrupted run.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "coopt/io/outcome_file.h"
#include "coopt/study/continuation.h"

namespace coopt {

/// For a fresh study: removes each planned point's outcome.json, so that an earlier study's
/// points in DIR never pass for this one's on a later resume. Throws std::runtime_error.
void clearPointOutcomes(const std::string& directory, const std::vector<study::StudyPoint>& points);

/// A point's outcome.json if a resume keeps it: there, of this point (labels index, and
/// value_label holding exactly its value unless the point's value is NaN), not interrupted,
/// and a verified point's solution.json beside it. Anything else is solved again.
std::optional<io::RunOutcome> finishedPoint(const std::string& directory, const study::StudyPoint& point,
                                            const std::string& value_label);

/// The row of a kept point: its index, value and warm_from, and its run as written.
study::PointResult keptRow(const study::StudyPoint& point, const io::RunOutcome& outcome);

/// The finished points of DIR among `points` (finishedPoint each), their rows completed by
/// `complete` (a sweep's sensitivity), each verified one's solution read for `problem`.
study::FinishedPoints finishedPoints(const std::string& directory, const std::vector<study::StudyPoint>& points,
                                     const std::string& value_label, const TrajectoryProblem& problem,
                                     const std::function<void(study::PointResult&)>& complete = {});

}  // namespace coopt
