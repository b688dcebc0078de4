// coopt/nlp_multipliers.h: the multipliers of a point of a coopt::Nlp, in the NLP's own
// variable and constraint order and units, with the solver's signs (coopt/ipopt_solver.h,
// SolverResult): grad F + J^T constraints - lower + upper = 0 at an optimum, lower, upper >= 0.
// A solver given them with a primal point near that optimum starts its duals there too.
#pragma once

#include <Eigen/Core>

namespace coopt {

struct NlpMultipliers {
  Eigen::VectorXd constraints;   ///< one per constraint (Nlp::numConstraints())
  Eigen::VectorXd lower, upper;  ///< one per variable (Nlp::numVariables()), of its lower and upper bound

  /// Sized for an NLP of `variables` and `constraints`, and finite throughout.
  bool fits(int variables, int constraints_count) const {
    return constraints.size() == constraints_count && lower.size() == variables && upper.size() == variables &&
           constraints.allFinite() && lower.allFinite() && upper.allFinite();
  }
};

}  // namespace coopt
