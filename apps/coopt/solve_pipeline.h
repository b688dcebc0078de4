// solve_pipeline.h: one solve from problem to verified record: transcribe with
// DesignCollocation, solve with Ipopt, re-simulate the optimal inputs.
#pragma once

#include "coopt/collocation_options.h"
#include "coopt/ipopt_solver.h"
#include "coopt/open_loop_verification.h"
#include "coopt/solution_files.h"
#include "coopt/trajectory_problem.h"

namespace coopt {

struct SolveOutcome {
  SolverResult solver;
  SolutionRecord record;  ///< meaningful when isSuccess(solver.status)
};

/// Throws std::invalid_argument for bad input (problem, options, or a guess whose
/// dynamics are not finite); solver failures come back in the outcome's status. With
/// warm_start, the solve starts from it (resampled onto this mesh) instead of the
/// problem's guess.
SolveOutcome solveProblem(const TrajectoryProblem& problem, const CollocationOptions& collocation,
                          const IpoptOptions& ipopt, const VerificationOptions& verification = {},
                          const Trajectory* warm_start = nullptr);

}  // namespace coopt
