// coopt/solver_stats.h: how a solve ended and what it cost, independent of the solver
// library. Defined once: the solver's result, a solve's report and a study's run summary
// all hold this one struct.
#pragma once

#include <string>

#include "coopt/solver_status.h"

namespace coopt {

struct SolverStats {
  SolverStatus status = SolverStatus::kInternalError;
  std::string message;      ///< statusMessage(status), or what was wrong with an option
  double objective = 0.0;   ///< F at the last iterate (SI)
  int iterations = 0;
  double wall_time = 0.0;   ///< seconds spent in the solver, evaluations included
  double evaluation_time = 0.0;  ///< of which in the NLP's evaluations (the rest is the solver's)
  std::string hessian;      ///< the Hessian used: "exact" or "limited-memory"
  std::string scaling;      ///< "auto" (the NLP's factors), "gradient-based", "off", or another
                            ///< Ipopt nlp_scaling_method named with a raw option
  long objective_evaluations = 0, gradient_evaluations = 0;
  long constraint_evaluations = 0, jacobian_evaluations = 0, hessian_evaluations = 0;

  bool converged() const { return isSuccess(status); }
};

}  // namespace coopt
