// task_options.h: what every command on a problem of several tasks (or of phases) takes from
// the command line, read one way: the problem, --set's settings (io::applyTaskSettings),
// --threads and Ipopt's options, the raw --ipopt ones after --set. What such a problem cannot
// take yet (--config, the collocation options, --init, meshes) would be ignored, so it is
// refused by name.
#pragma once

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

}  // namespace coopt
