// phases_command.h: `coopt solve NAME` for a problem of phases joined by links (an impact's
// reset map, continuity): one solve of the whole trajectory, each phase's duration, objective
// and verification, each link checked through the re-simulation, and each phase's solution in
// DIR/PHASE/.
#pragma once

#include <ostream>
#include <string>

#include "coopt/co_design_problem.h"
#include "coopt/io/program_request.h"
#include "coopt/study/solve.h"
#include "solve_args.h"

namespace coopt {

/// Exit code (exit_code.h): solved and verified, a solve failed, not verified, interrupted.
/// With args.plot, each phase's figures too (as coopt plot DIR/PHASE); from the setup's
/// start (--init), or with args.refine each phase's mesh refined (io::solvePrepared).
int runPhases(const io::ProgramSetup& setup, const SolveArgs& args, std::ostream& out);

}  // namespace coopt
