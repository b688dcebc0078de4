// coopt/io/problem_description.h: what `coopt list` and `coopt describe` print about a
// problem (or a problem of several tasks sharing a design), and what Python's
// coopt.describe(name) returns.
#pragma once

#include <ostream>
#include <string>

#include "coopt/co_design_problem.h"
#include "coopt/trajectory_problem.h"

namespace coopt::io {

/// "12 states, 3 inputs, 3 parameters".
std::string sizesLine(const TrajectoryProblem& problem);

/// States, inputs and parameters with units and bounds, boundary conditions, cost,
/// defaults and description.
void describeProblem(std::ostream& out, const TrajectoryProblem& problem);

/// "3 tasks, 3 design parameters".
std::string sizesLine(const CoDesignProblem& problem);

/// The problem, its combination and the shared design (once); the first task in full
/// (describeProblem, indented), each other task by what differs from it; the settings keys,
/// `task.NAME.KEY` among them. The problem must be valid (coopt::validate).
void describeTasks(std::ostream& out, const CoDesignProblem& problem);

}  // namespace coopt::io
