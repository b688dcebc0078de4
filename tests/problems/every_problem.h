// Every problem coopt knows, for the suites that run over all of them: the built-in ones
// and the example out-of-tree plugin (examples/pendulum_plugin, built by tests/).
#pragma once

#include "coopt/plugin.h"
#include "builtin_problems.h"

namespace coopt::testing {

inline const ProblemRegistry& everyProblem() {
  static const ProblemRegistry registry = [] {
    ProblemRegistry r = builtinProblems();
    loadPlugin(COOPT_EXAMPLE_PLUGIN, r);
    return r;
  }();
  return registry;
}

}  // namespace coopt::testing
