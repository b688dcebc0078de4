// coopt/study/solve.h: one solve from problem to verified report, the call every front end
// makes (the command line, the studies, the tests, your program):
//
//   coopt::TrajectoryProblem problem = makeMyProblem();
//   coopt::study::SolveOptions options;       // the problem's own defaults, Ipopt's defaults
//   options.collocation.knots = 41;
//   coopt::study::SolveReport r = coopt::study::solve(problem, options);
//   if (r.good()) std::cout << r.solver.objective << "\n";
//   coopt::study::ProgramReport h = coopt::study::solve(hopper_jump::makeProblem());  // phases
//
// Every solve is of a co-design program (coopt/co_design_problem.h), transcribed by
// DesignCollocation; a single problem is its one-phase program, and its report is that
// phase's. It checks that the dynamics are finite where the solve starts, solves with Ipopt,
// reports the sensitivities, re-simulates the optimal inputs (coopt/open_loop_verification.h,
// through the links for phases) and estimates the error per interval.
//
// Pitfalls:
//  1. Bad input (a malformed problem, bad options, a guess the dynamics cannot evaluate)
//     throws std::invalid_argument; a solver failure does not throw: it is in r.solver.status
//     (an option Ipopt refuses: SolverStatus::kInvalidOption, r.solver.message says which).
//  2. Ipopt's linear solver, MUMPS, is not thread-safe: never run two solves at once in one
//     process. Studies run in sequence, or in child processes (coopt/study/multistart.h).
//  3. options.stop (coopt/stop_token.h) ends the solve at Ipopt's next iteration once the
//     caller requests it: r.solver.status is kInterrupted and r keeps the last iterate, as
//     for any failure. The caller owns signals; this library installs no handler.
//  4. It writes nothing and prints nothing; coopt/io/solution_files.h writes the report.
//  5. A program of several phases or tasks orders MUMPS's factorisation by AMD
//     (IpoptOptions::mumps_pivot_order = 0; a raw mumps_pivot_order still wins): MUMPS's own
//     choice there, METIS, ordered the same KKT matrix differently run to run. A single
//     problem keeps MUMPS's own choice (docs/tasks-and-phases.md).
//  6. A warm start from an earlier optimum should say so (WarmStartKind::kNearbyOptimum);
//     left a guess, Ipopt treats it as one. Its multipliers (warm_multipliers) are used on
//     the same layout (coopt/study/multipliers.h) and carried to another mesh of the same
//     transcription (coopt/multiplier_places.h); another transcription's are left out.
#pragma once

#include <optional>

#include "coopt/co_design_problem.h"
#include "coopt/collocation_options.h"
#include "coopt/derivative_check.h"
#include "coopt/ipopt_options.h"
#include "coopt/open_loop_verification.h"
#include "coopt/stop_token.h"
#include "coopt/study/program_report.h"
#include "coopt/study/solve_report.h"
#include "coopt/trajectory.h"
#include "coopt/trajectory_problem.h"

namespace coopt::study {

/// What a warm start is. A guess (a random start, a rough path) starts Ipopt as any guess
/// does, its barrier parameter at 0.1, which first pushes the point off every bound it rides.
/// The optimum of a nearby problem or mesh (a sweep's neighbour, a coarser mesh's answer,
/// --init) starts it at SolveOptions::warm_mu_init instead: the bat on 161 knots from its
/// 81-knot point alone converges in 15 iterations to 265.78 ms, where 0.1 takes 58 to another
/// optimum, 302.7 ms. With multipliers (warm_multipliers) that start the duals too, a start
/// that misses this problem's constraints (a neighbour's optimum, another mesh's) begins
/// under Ipopt's adaptive barrier instead (IpoptWarmStart; StartRecord::moved): 10
/// iterations there. A nearby start that fails is solved again from the problem's own guess
/// with the options as given (SolveReport::start says so).
enum class WarmStartKind { kGuess, kNearbyOptimum };

struct SolveOptions {
  /// How to transcribe; unset, each phase takes its problem's defaults; set, every phase takes it.
  std::optional<CollocationOptions> collocation;
  /// Ipopt's settings.
  IpoptOptions ipopt;
  /// Threads that evaluate the NLP's Jacobian and Hessian (PhaseCollocation::setThreads;
  /// 0 = the hardware's). The results are the same bits for any count.
  int threads = 0;
  /// The re-simulation's tolerances.
  VerificationOptions verification;
  /// Start here (resampled onto the mesh) instead of the problem's guess. A single
  /// problem's (one phase's); a program of several starts from a ProgramStart.
  std::optional<Trajectory> warm_start;
  /// What warm_start is (see WarmStartKind).
  WarmStartKind warm_start_kind = WarmStartKind::kGuess;
  /// The nearby optimum's multipliers (SolveReport::multipliers): with a kNearbyOptimum
  /// warm start of the same layout they start Ipopt's duals too, of another mesh of the
  /// same transcription they are carried to this one first; otherwise they are not used.
  /// SolveReport::start says which.
  std::optional<SolutionMultipliers> warm_multipliers;
  /// Ipopt's mu_init from a nearby optimum (an mu_init among ipopt.raw wins).
  double warm_mu_init = 1e-7;
  /// Check every derivative of the NLP against finite differences where the solve starts and
  /// where it ends (coopt/derivative_check.h; seconds at the bat's 81 knots).
  bool check_derivatives = false;
  DerivativeCheckOptions derivative_check;
  /// Ends the solve at the next iteration once requested (kInterrupted); copies share it.
  StopToken stop;
};

/// The collocation options a solve uses: options.collocation if set, else the problem's defaults.
CollocationOptions collocationOf(const TrajectoryProblem& problem, const SolveOptions& options);

/// A problem with the options to solve it: what typed edits (coopt/study/problem_edit.h)
/// change, and what a study point starts from.
struct SolveSetup {
  TrajectoryProblem problem;
  SolveOptions options;
};

/// Solves `problem` (see the file comment): its one-phase program's only report.
SolveReport solve(const TrajectoryProblem& problem, const SolveOptions& options = {});
/// Solves a co-design program, reported task by task (coopt/study/program_report.h); from
/// `start` if it fits the program. Bad input throws std::invalid_argument naming the task;
/// a solver failure is in r.solver.status, and the tasks' reports say where.
ProgramReport solve(const CoDesignProblem& problem, const SolveOptions& options = {},
                    const ProgramStart* start = nullptr);
inline SolveReport solve(const SolveSetup& setup) { return solve(setup.problem, setup.options); }

}  // namespace coopt::study
