// coopt/constraint_violations.h: "which constraint is infeasible?" After a failed solve,
// the largest violations at the solver's last point, each named in the problem's terms
// (PhaseCollocation::constraintLabel, variableLabel): a state's defect on an interval,
// a boundary condition, the duration, or a bound on a state, input, parameter or step.
#pragma once

#include <string>
#include <vector>

#include "coopt/phase_collocation.h"

namespace coopt {

struct Violation {
  double amount = 0.0;  ///< how far outside its bounds, in the row's or variable's own units
  std::string what;
};

/// Up to `count` violations larger than `threshold`, largest first; a non-finite row or
/// variable counts as infinitely violated.
std::vector<Violation> largestViolations(PhaseCollocation& nlp, const double* z, int count = 5,
                                         double threshold = 1e-6);

}  // namespace coopt
