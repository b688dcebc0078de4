#include "coopt/solver_status.h"

namespace coopt {

std::string statusName(SolverStatus s) {
  switch (s) {
    case SolverStatus::kSolveSucceeded: return "Solve_Succeeded";
    case SolverStatus::kSolvedToAcceptableLevel: return "Solved_To_Acceptable_Level";
    case SolverStatus::kInfeasibleProblemDetected: return "Infeasible_Problem_Detected";
    case SolverStatus::kSearchDirectionTooSmall: return "Search_Direction_Becomes_Too_Small";
    case SolverStatus::kDivergingIterates: return "Diverging_Iterates";
    case SolverStatus::kUserRequestedStop: return "User_Requested_Stop";
    case SolverStatus::kMaximumIterationsExceeded: return "Maximum_Iterations_Exceeded";
    case SolverStatus::kMaximumCpuTimeExceeded: return "Maximum_CpuTime_Exceeded";
    case SolverStatus::kRestorationFailed: return "Restoration_Failed";
    case SolverStatus::kErrorInStepComputation: return "Error_In_Step_Computation";
    case SolverStatus::kNotEnoughDegreesOfFreedom: return "Not_Enough_Degrees_Of_Freedom";
    case SolverStatus::kInvalidProblemDefinition: return "Invalid_Problem_Definition";
    case SolverStatus::kInvalidOption: return "Invalid_Option";
    case SolverStatus::kInvalidNumberDetected: return "Invalid_Number_Detected";
    case SolverStatus::kNotSolved: return "Not_Solved";
    case SolverStatus::kInterrupted: return "Interrupted";
    case SolverStatus::kInternalError: return "Internal_Error";
  }
  return "Internal_Error";
}

SolverStatus statusFromName(const std::string& name) {
  for (int s = 0; s <= static_cast<int>(SolverStatus::kInternalError); ++s)
    if (statusName(static_cast<SolverStatus>(s)) == name) return static_cast<SolverStatus>(s);
  return SolverStatus::kInternalError;
}

std::string statusMessage(SolverStatus s) {
  switch (s) {
    case SolverStatus::kSolveSucceeded: return "converged to a local optimum within the tolerance";
    case SolverStatus::kSolvedToAcceptableLevel: return "converged only to the acceptable tolerance";
    case SolverStatus::kInfeasibleProblemDetected: return "the constraints look infeasible (locally); check bounds and boundary conditions";
    case SolverStatus::kSearchDirectionTooSmall: return "the search direction became too small to make progress";
    case SolverStatus::kDivergingIterates: return "the iterates diverged; the problem may be unbounded";
    case SolverStatus::kUserRequestedStop: return "stopped on request";
    case SolverStatus::kMaximumIterationsExceeded: return "the iteration limit was reached before convergence (raise --max-iter)";
    case SolverStatus::kMaximumCpuTimeExceeded: return "the CPU time limit was reached before convergence";
    case SolverStatus::kRestorationFailed: return "the feasibility restoration phase failed";
    case SolverStatus::kErrorInStepComputation: return "the linear solver failed to compute a step";
    case SolverStatus::kNotEnoughDegreesOfFreedom: return "more equality constraints than variables";
    case SolverStatus::kInvalidProblemDefinition: return "the problem definition is invalid (e.g. inconsistent bounds)";
    case SolverStatus::kInvalidOption: return "an Ipopt option was rejected";
    case SolverStatus::kInvalidNumberDetected: return "the model returned a non-finite value where the solver could not recover";
    case SolverStatus::kNotSolved: return "the solve did not run";
    case SolverStatus::kInterrupted: return "interrupted (a signal, or the caller's stop request) before convergence";
    case SolverStatus::kInternalError: return "Ipopt failed internally";
  }
  return "Ipopt failed internally";
}

bool isSuccess(SolverStatus s) {
  return s == SolverStatus::kSolveSucceeded || s == SolverStatus::kSolvedToAcceptableLevel;
}

}  // namespace coopt
