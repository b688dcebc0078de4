// tasks_command.h: `coopt solve NAME` for a problem of several tasks sharing a design
// (coopt/co_design_problem.h): the shared design by the weighted sum and by the worst case,
// each task's objective at each and at its own best design (the task solved alone), and the
// price of sharing; each task's solution in DIR/COMBINATION/TASK/.
#pragma once

#include <ostream>

#include "coopt/problem_registry.h"
#include "solve_args.h"

namespace coopt {

/// Exit code (exit_code.h): solved and verified, a solve failed, not verified, bad input, interrupted.
int runTasks(const MultiTaskEntry& entry, const SolveArgs& args, std::ostream& out);

}  // namespace coopt
