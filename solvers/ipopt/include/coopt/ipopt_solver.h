// coopt/ipopt_solver.h: solves a coopt::Nlp with Ipopt (interior point, MUMPS).
//
//   coopt::IpoptSolver solver(options);
//   coopt::SolverResult result = solver.solve(nlp);
//   if (!coopt::isSuccess(result.status)) std::cerr << result.message;
//
// Pitfalls:
//  1. Ipopt's headers stay inside this library; users see only this header.
//  2. An option Ipopt rejects (unknown name, wrong type or value) ends the solve with
//     kInvalidOption and a message naming the option; it never throws.
#pragma once

#include <string>

#include <Eigen/Core>

#include "coopt/ipopt_options.h"
#include "coopt/nlp.h"
#include "coopt/solver_status.h"

namespace coopt {

struct SolverResult {
  SolverStatus status = SolverStatus::kInternalError;
  std::string message;      ///< statusMessage(status), or what was wrong with an option
  Eigen::VectorXd z;        ///< the last iterate (the solution when isSuccess(status))
  /// Ipopt's multipliers at z, unscaled, with grad F + J^T lambda - z_lower + z_upper = 0 and
  /// z_lower, z_upper >= 0: at an optimum, dF*/d(lower bound) = z_lower and
  /// dF*/d(upper bound) = -z_upper, dF*/d(g_l or g_u of an active row) = -lambda.
  Eigen::VectorXd lower_bound_multipliers, upper_bound_multipliers, constraint_multipliers;
  double objective = 0.0;
  int iterations = 0;
  double wall_time = 0.0;   ///< seconds spent in Ipopt, evaluations included
  std::string hessian;       ///< the Hessian used: "exact" or "limited-memory"
  std::string scaling;       ///< the scaling used: "auto" (the NLP's factors), "gradient-based", "off", or
                             ///< another Ipopt nlp_scaling_method named with a raw option
  double evaluation_time = 0.0;  ///< of which in the NLP's evaluations (the rest is Ipopt's)
  long objective_evaluations = 0, gradient_evaluations = 0;
  long constraint_evaluations = 0, jacobian_evaluations = 0, hessian_evaluations = 0;
};

class IpoptSolver {
 public:
  explicit IpoptSolver(IpoptOptions options = {});
  SolverResult solve(Nlp& nlp) const;

 private:
  IpoptOptions options_;
};

}  // namespace coopt
