// coopt/ipopt_solver.h: solves a coopt::Nlp with Ipopt (interior point, MUMPS).
//
//   coopt::IpoptSolver solver(options);
//   coopt::SolverResult result = solver.solve(nlp);
//   if (!coopt::isSuccess(result.status)) std::cerr << result.message;
//
// Pitfalls:
//  1. Ipopt's headers stay inside this library; users see only this header.
//  2. A stop requested on `stop` (coopt/stop_token.h, from a signal handler or another
//     thread) ends the solve at Ipopt's next iteration with kInterrupted and the last iterate.
//  3. An option Ipopt rejects (unknown name, wrong type or value) ends the solve with
//     kInvalidOption and a message naming the option; it never throws.
//  4. Multipliers to start from (coopt/nlp_multipliers.h) turn on Ipopt's
//     warm_start_init_point, begun as IpoptOptions::warm_start says (a raw option still
//     wins; SolverResult::dual_start says which); they are only worth giving with a primal
//     point near the optimum they belong to.
#pragma once

#include <string>

#include <Eigen/Core>

#include "coopt/ipopt_options.h"
#include "coopt/nlp.h"
#include "coopt/nlp_multipliers.h"
#include "coopt/solver_stats.h"
#include "coopt/stop_token.h"

namespace coopt {

/// How Ipopt began from given multipliers (IpoptWarmStart).
enum class DualStart {
  kNone,       ///< none given: Ipopt's own start of the duals
  kAtOptimum,  ///< the start met the constraints: small pushes, the barrier as set
  kMoved,      ///< it violated them: larger pushes, the adaptive barrier
};

/// The result of a solve: how it ended and what it cost (SolverStats, which reports keep),
/// with the last iterate and its multipliers (which only the transcription can interpret).
struct SolverResult : SolverStats {
  Eigen::VectorXd z;        ///< the last iterate (the solution when isSuccess(status))
  /// Ipopt's multipliers at z, unscaled, with grad F + J^T lambda - z_lower + z_upper = 0 and
  /// z_lower, z_upper >= 0: at an optimum, dF*/d(lower bound) = z_lower and
  /// dF*/d(upper bound) = -z_upper, dF*/d(g_l or g_u of an active row) = -lambda.
  Eigen::VectorXd lower_bound_multipliers, upper_bound_multipliers, constraint_multipliers;
  DualStart dual_start = DualStart::kNone;
};

class IpoptSolver {
 public:
  explicit IpoptSolver(IpoptOptions options = {});
  /// duals: multipliers to begin with, at nlp.initialPoint() (they must fit the NLP:
  /// NlpMultipliers::fits, else kInvalidOption); null: Ipopt's own start of the duals.
  SolverResult solve(Nlp& nlp, const StopToken& stop = {}, const NlpMultipliers* duals = nullptr) const;

 private:
  IpoptOptions options_;
};

}  // namespace coopt
