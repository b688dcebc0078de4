// coopt/io/solution_reader.h: a saved DIR/solution.json read back as a trajectory of its
// problem, to warm-start another solve (`coopt solve NAME --init DIR/solution.json`).
//
// Pitfalls:
//  1. The file must be a solution of this problem: same name, same state, input and
//     parameter names in the same order. A solution of another problem is refused, not
//     reinterpreted.
//  2. Its rows are nodes of whatever transcription and mesh wrote it; PhaseCollocation's
//     setInitialGuess resamples them onto the new mesh.
//  3. Its multipliers ("multipliers", with the layout they index) are read too; a file
//     written before they were saved has none. Whether they fit is the solve's to decide
//     (coopt/study/multipliers.h): another mesh's are not used.
#pragma once

#include <string>

#include "coopt/study/warm_point.h"
#include "coopt/trajectory.h"
#include "coopt/trajectory_problem.h"

namespace coopt::io {

/// The trajectory (t, x, u, params) of `path` for `problem`. Throws std::invalid_argument
/// naming the file and what is wrong: unreadable, not JSON (with line and column), a
/// missing or malformed field, another problem, or non-finite or decreasing values.
Trajectory readSolutionTrajectory(const std::string& path, const TrajectoryProblem& problem);

/// The same from the file's text; `source` names it in messages.
Trajectory parseSolutionTrajectory(const std::string& text, const std::string& source,
                                   const TrajectoryProblem& problem);

/// The trajectory and the multipliers, if the file has them; throws as above, and for a
/// malformed "multipliers" section.
study::WarmPoint readSolution(const std::string& path, const TrajectoryProblem& problem);
study::WarmPoint parseSolution(const std::string& text, const std::string& source, const TrajectoryProblem& problem);

}  // namespace coopt::io
