// coopt/design_sensitivity.h: what each design limit and each model constant is worth at an
// optimum, from the solver's multipliers and one exact Jacobian (no re-solve):
//
//   parameter at a bound   dJ*/d(bound) = +z_L (lower) or -z_U (upper), Ipopt's bound
//                          multiplier (summed over the alpha copies when augmented);
//   interior parameter     dL/dp, the reduced gradient: ~0 at an optimum, a check;
//   fixed parameter        dJ*/dp = dL/dp (lo = hi: Ipopt 3.11 returns no multiplier);
//   model constant c       dJ*/dc = dL/dc = lambda^T dG/dc (the envelope theorem), with the
//                          plant's constants made parameters (coopt/model_constants.h).
//
// L = F + lambda^T G is the Lagrangian with Ipopt's signs (grad F + J^T lambda - z_L + z_U = 0),
// so each figure is the first-order change of the optimal objective when that one number
// moves, in SI objective units per SI unit of the number (the bat: s/kg, which is ms/g).
//
// Pitfalls:
//  1. The figures are first-order: a bound whose multiplier is 0 may still start to cost
//     once it moves far, and a move that changes which bounds are active is not covered.
//  2. They hold at a local optimum only: report them for converged solves.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "coopt/phase_collocation.h"
#include "coopt/nlp.h"
#include "coopt/trajectory_problem.h"

namespace coopt {

struct ParameterSensitivity {
  std::string name;
  std::string kind;         ///< "lower bound", "upper bound", "interior", "fixed" or "model constant"
  double value = 0.0;       ///< the parameter's or constant's value (SI)
  double derivative = 0.0;  ///< dJ*/d(value), SI objective units per SI unit
  std::string unit;         ///< the value's SI unit, if the problem or plant names it
};

/// The solver's multipliers at z, unscaled, Ipopt's convention (see above).
struct Multipliers {
  Eigen::VectorXd constraints;  ///< lambda, one per constraint
  Eigen::VectorXd lower, upper;  ///< z_L, z_U >= 0, one per variable
};

/// grad F + J^T lambda at z (sigma = 1): the Lagrangian's gradient. Throws
/// std::runtime_error when the NLP cannot be evaluated at z.
Eigen::VectorXd lagrangianGradient(Nlp& nlp, const double* z, const Eigen::VectorXd& lambda);

/// What a named constraint of the problem language (coopt/problem_terms.h) is worth at an
/// optimum: the first-order change of J* when its active bound moves, -lambda (summed over
/// the nodes for a path constraint: the bound moved at every node at once). For the bat's
/// mass budget, s/kg: the price of a gram in ms.
struct ConstraintSensitivity {
  std::string name;
  std::string kind;      ///< "path", "boundary", "integral" or "design"
  int output = 0;        ///< which output of a vector constraint
  double value = 0.0;    ///< at the optimum; a path constraint's: the node closest to a bound
  double lower = 0.0, upper = 0.0;
  /// "lower", "upper", "equality" or "" (inactive): the side its multipliers press on, if a
  /// node is within 1e-5 of that bound (relative, or absolute below 1).
  std::string active;
  /// Path constraints: nodes (and Hermite-Simpson midpoints, PathConstraint::at_midpoints)
  /// near a bound whose multiplier is at least 1e-3 of the largest.
  int active_nodes = 0;
  double derivative = 0.0;  ///< dJ*/d(active bound), SI objective units per SI unit
  std::string unit;
};

/// One entry per output of each named constraint, in the order of the NLP's rows. lambda:
/// the solver's constraint multipliers at z (Ipopt's signs).
std::vector<ConstraintSensitivity> constraintSensitivities(PhaseCollocation& nlp, const double* z,
                                                           const Eigen::VectorXd& lambda);

/// Every design parameter's figure (see above), then every model constant's. `problem` is
/// the one `nlp` was built from; z and the multipliers are the solver's at its optimum.
std::vector<ParameterSensitivity> designSensitivities(const TrajectoryProblem& problem, PhaseCollocation& nlp,
                                                      const double* z, const Multipliers& multipliers);

}  // namespace coopt
