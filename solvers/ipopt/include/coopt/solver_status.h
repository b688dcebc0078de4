// coopt/solver_status.h: how a solve ended, independent of the solver library.
#pragma once

#include <string>

namespace coopt {

enum class SolverStatus {
  kSolveSucceeded,
  kSolvedToAcceptableLevel,
  kInfeasibleProblemDetected,
  kSearchDirectionTooSmall,
  kDivergingIterates,
  kUserRequestedStop,
  kMaximumIterationsExceeded,
  kMaximumCpuTimeExceeded,
  kRestorationFailed,
  kErrorInStepComputation,
  kNotEnoughDegreesOfFreedom,
  kInvalidProblemDefinition,
  kInvalidOption,
  kInvalidNumberDetected,
  kNotSolved,  ///< never ran (a study point refused before its solve)
  kInterrupted,  ///< stopped by the caller's StopToken (coopt/stop_token.h), the last iterate kept
  kInternalError,
};

/// The name in Ipopt's spelling, e.g. "Solve_Succeeded".
std::string statusName(SolverStatus status);
/// One sentence a user can act on.
std::string statusMessage(SolverStatus status);
/// The status of a name statusName gives; kInternalError for any other text.
SolverStatus statusFromName(const std::string& name);
/// True for a converged point (to the tolerance, or to the acceptable tolerance).
bool isSuccess(SolverStatus status);

}  // namespace coopt
