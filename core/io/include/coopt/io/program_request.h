// coopt/io/program_request.h: a problem of several tasks or phases asked for by name and
// text, as a single problem is (coopt/io/solve_request.h): the command line's `coopt solve
// NAME --set task.steep.knots=91 --init DIR/solution.json --refine 1e-6` and Python's
// coopt.solve(name, settings=..., init=..., refine=...) fill the same SolveRequest, and
// prepareProgram turns it into the program, its options and its start, so both solve the
// same thing from the same words.
//
//   coopt::io::ProgramSetup s = coopt::io::prepareProgram(*coopt::builtinProblems().findTasks("hopper_jump"), request);
//   coopt::study::ProgramReport r = coopt::io::solvePrepared(s, request);
//
// Order: the settings (io::applyTaskSettings: task.NAME.KEY for one task, KEY for every one),
// then the raw Ipopt options, then the start (read for the edited problem's combination).
// What such a problem cannot take yet (--config, the collocation options, meshes, a start
// given as a document, --init with --refine, --bound-midpoints, --check-derivatives) would be
// ignored, so it is refused by name.
#pragma once

#include <optional>

#include "coopt/co_design_problem.h"
#include "coopt/io/solve_request.h"
#include "coopt/problem_registry.h"
#include "coopt/study/program_report.h"
#include "coopt/study/solve.h"

namespace coopt::io {

struct ProgramSetup {
  CoDesignProblem problem;
  study::SolveOptions options;  ///< collocation unset: each task's own defaults, the settings' edits among them
  std::optional<study::ProgramStart> start;  ///< --init's, for problem.combination
};

/// entry's problem, prepared by the request (see the file comment; request.problem is not
/// read). Throws std::invalid_argument naming what is wrong: an option it does not take, a
/// bad setting or raw option, a saved solution that is not its own.
ProgramSetup prepareProgram(const MultiTaskEntry& entry, const SolveRequest& request);

/// One solve from the setup's start, or (request.refine > 0) the refinement of each task's
/// own mesh (study::refineMesh).
study::ProgramReport solvePrepared(const ProgramSetup& setup, const SolveRequest& request);

}  // namespace coopt::io
