// coopt/io/problem_description.h: what `coopt list` and `coopt describe` print about a
// problem, and what Python's coopt.describe(name) returns.
#pragma once

#include <ostream>
#include <string>

#include "coopt/trajectory_problem.h"

namespace coopt::io {

/// "12 states, 3 inputs, 3 parameters".
std::string sizesLine(const TrajectoryProblem& problem);

/// States, inputs and parameters with units and bounds, boundary conditions, cost,
/// defaults and description.
void describeProblem(std::ostream& out, const TrajectoryProblem& problem);

}  // namespace coopt::io
