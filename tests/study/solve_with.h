// solve_with.h: the tests' shorthand for coopt::study::solve with a mesh and Ipopt options.
#pragma once

#include "coopt/study/solve.h"

namespace coopt {

inline study::SolveReport solveWith(const TrajectoryProblem& problem, const CollocationOptions& collocation,
                                    const IpoptOptions& ipopt = {}, const Trajectory* warm_start = nullptr) {
  study::SolveOptions options;
  options.collocation = collocation;
  options.ipopt = ipopt;
  if (warm_start) options.warm_start = *warm_start;
  return study::solve(problem, options);
}

}  // namespace coopt
