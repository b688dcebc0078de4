// builtin_problems.h: the problems built into this copy of coopt, one per folder under
// problems/ (CMake finds them and generates the function that registers them all).
#pragma once

#include "coopt/problem_registry.h"

namespace coopt {

/// Every built-in problem, registered once on first use.
const ProblemRegistry& builtinProblems();

}  // namespace coopt
