// task_options.h: what every command on a problem of several tasks (or of phases) takes from
// the command line, read one way: the problem, --set's settings (io::applyTaskSettings),
// --threads and Ipopt's options, the raw --ipopt ones after --set, --init's file (read by the
// commands, coopt/io/program_solution_reader.h). What such a problem cannot take yet
// (--config, the collocation options, meshes) would be ignored, so it is refused by name.
#pragma once

#include <string>

#include "coopt/co_design_problem.h"
#include "coopt/problem_registry.h"
#include "coopt/study/solve.h"
#include "solve_args.h"

namespace coopt {

/// entry's problem with args' settings, and the options of its shared solves. Throws
/// std::invalid_argument naming an option such a problem does not take, a bad setting or a
/// bad raw option (exit 2).
void prepareTasks(const MultiTaskEntry& entry, const SolveArgs& args, CoDesignProblem& problem,
                  study::SolveOptions& options);

/// The solve, or with --refine (args.refine > 0) the refinement of each task's mesh
/// (study::refineMesh). Throws std::invalid_argument for --init with --refine.
study::ProgramReport solveOrRefine(const CoDesignProblem& problem, const study::SolveOptions& options,
                                   const study::ProgramStart* start, const SolveArgs& args);

/// What a refinement to `tolerance` (0: none) left unmet in the first task that stopped short
/// of it (study::shortfall, named by its task); empty if none did.
std::string refinementShortfall(const study::ProgramReport& report, double tolerance);

/// One line per task that was refined: its solves, first and last intervals, largest estimate.
std::string refinementNote(const study::ProgramReport& report);

/// How a program's solve started, for its status line: "" from the guesses,
/// " (from the saved solution and its multipliers)", ...
std::string startNote(const study::ProgramReport& report);

}  // namespace coopt
