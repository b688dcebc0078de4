#include "coopt/ipopt_solver.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include "nlp_adapter.h"

namespace coopt {
namespace {

SolverStatus fromIpopt(Ipopt::ApplicationReturnStatus s) {
  using A = Ipopt::ApplicationReturnStatus;
  switch (s) {
    case A::Solve_Succeeded: return SolverStatus::kSolveSucceeded;
    case A::Solved_To_Acceptable_Level: return SolverStatus::kSolvedToAcceptableLevel;
    case A::Infeasible_Problem_Detected: return SolverStatus::kInfeasibleProblemDetected;
    case A::Search_Direction_Becomes_Too_Small: return SolverStatus::kSearchDirectionTooSmall;
    case A::Diverging_Iterates: return SolverStatus::kDivergingIterates;
    case A::User_Requested_Stop: return SolverStatus::kUserRequestedStop;
    case A::Maximum_Iterations_Exceeded: return SolverStatus::kMaximumIterationsExceeded;
    case A::Maximum_CpuTime_Exceeded: return SolverStatus::kMaximumCpuTimeExceeded;
    case A::Restoration_Failed: return SolverStatus::kRestorationFailed;
    case A::Error_In_Step_Computation: return SolverStatus::kErrorInStepComputation;
    case A::Not_Enough_Degrees_Of_Freedom: return SolverStatus::kNotEnoughDegreesOfFreedom;
    case A::Invalid_Problem_Definition: return SolverStatus::kInvalidProblemDefinition;
    case A::Invalid_Option: return SolverStatus::kInvalidOption;
    case A::Invalid_Number_Detected: return SolverStatus::kInvalidNumberDetected;
    default: return SolverStatus::kInternalError;
  }
}

// Sets one option by name with the type Ipopt registered for it; returns what is wrong, or "".
std::string setRawOption(Ipopt::IpoptApplication& app, const std::string& name,
                         const std::string& value) {
  const Ipopt::SmartPtr<const Ipopt::RegisteredOption> reg = app.RegOptions()->GetOption(name);
  if (Ipopt::IsNull(reg)) return "unknown Ipopt option '" + name + "'";
  const std::string bad = "Ipopt option '" + name + "' rejects the value '" + value + "'";
  char* end = nullptr;
  switch (reg->Type()) {
    case Ipopt::OT_Number: {
      const double v = std::strtod(value.c_str(), &end);
      if (*end != '\0' || !app.Options()->SetNumericValue(name, v)) return bad;
      return "";
    }
    case Ipopt::OT_Integer: {
      const long v = std::strtol(value.c_str(), &end, 10);
      if (*end != '\0' || !app.Options()->SetIntegerValue(name, static_cast<Ipopt::Index>(v)))
        return bad;
      return "";
    }
    default:
      return app.Options()->SetStringValue(name, value) ? "" : bad;
  }
}

// The NLP's scale factors, if it proposes usable ones: each positive and finite.
bool proposedScaling(const Nlp& nlp, ScaleFactors& factors) {
  factors.variables.setOnes(nlp.numVariables());
  factors.constraints.setOnes(nlp.numConstraints());
  if (!nlp.scaleFactors(factors.objective, factors.variables, factors.constraints)) return false;
  const auto usable = [](const Eigen::VectorXd& v) { return v.allFinite() && (v.array() > 0.0).all(); };
  return factors.objective > 0.0 && std::isfinite(factors.objective) && usable(factors.variables) &&
         usable(factors.constraints);
}

// The largest violation of the constraints where Ipopt starts: nlp.initialPoint() moved
// into the variables' bounds (as Ipopt moves it); infinite where they cannot be evaluated.
double startViolation(Nlp& nlp) {
  Eigen::VectorXd lo(nlp.numVariables()), hi(nlp.numVariables());
  nlp.variableBounds(lo, hi);
  const Eigen::VectorXd z = nlp.initialPoint().cwiseMax(lo).cwiseMin(hi);
  Eigen::VectorXd g(nlp.numConstraints()), g_lo(nlp.numConstraints()), g_hi(nlp.numConstraints());
  nlp.constraintBounds(g_lo, g_hi);
  if (!z.allFinite() || !nlp.constraints(z.data(), g.data()) || !g.allFinite())
    return std::numeric_limits<double>::infinity();
  if (g.size() == 0) return 0.0;
  return (g_lo - g).cwiseMax(g - g_hi).cwiseMax(0.0).maxCoeff();
}

// Ipopt's nlp_scaling_method in coopt's words (IpoptOptions::scaling).
std::string scalingName(const std::string& method) {
  if (method == "user-scaling") return "auto";
  if (method == "none") return "off";
  return method;  // gradient-based, or another Ipopt method set with a raw option
}

}  // namespace

IpoptSolver::IpoptSolver(IpoptOptions options) : options_(std::move(options)) {
  validate(options_);
}

SolverResult IpoptSolver::solve(Nlp& nlp, const StopToken& stop, const NlpMultipliers* duals) const {
  SolverResult result;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("sb", "yes");  // no banner
  app->Options()->SetIntegerValue("print_level", options_.print_level);
  app->Options()->SetNumericValue("tol", options_.tolerance);
  app->Options()->SetIntegerValue("max_iter", options_.max_iterations);
  app->Options()->SetNumericValue("bound_relax_factor", options_.bound_relax_factor);
  app->Options()->SetStringValue("honor_original_bounds", options_.honor_original_bounds ? "yes" : "no");
  app->Options()->SetIntegerValue("mumps_mem_percent", options_.mumps_mem_percent);
  app->Options()->SetIntegerValue("mumps_pivot_order", options_.mumps_pivot_order);
  const bool exact = options_.hessian_approximation == "exact" ||
                     (options_.hessian_approximation == "auto" && nlp.hasHessian());
  result.hessian = exact ? "exact" : "limited-memory";
  if (exact && !nlp.hasHessian()) {
    result.status = SolverStatus::kInvalidOption;
    result.message = "hessian approximation 'exact' needs an NLP with a Hessian; this one has none";
    return result;
  }
  app->Options()->SetStringValue("hessian_approximation", result.hessian);
  ScaleFactors factors;
  const bool proposed = options_.scaling == "auto" && proposedScaling(nlp, factors);
  app->Options()->SetStringValue("nlp_scaling_method", options_.scaling == "off" ? "none"
                                                       : proposed            ? "user-scaling"
                                                                             : "gradient-based");
  if (duals) {
    if (!duals->fits(nlp.numVariables(), nlp.numConstraints())) {
      result.status = SolverStatus::kInvalidOption;
      result.message = "the starting multipliers do not fit this NLP (sizes or non-finite values)";
      return result;
    }
    // Ipopt's default pushes of 1e-3 move an optimum's point and duals off the bounds it
    // rides. The bat re-solved from its own optimum and duals: pushes of 1e-9 converge at
    // once to the same t_f (4e-16 apart); 1e-8 to 1e-5 take 2 to 9 iterations to a point
    // up to 1.4e-6 below it. That point is no other optimum: it is nearer the NLP's own,
    // which a tol of 1e-8 stops short of (docs/performance.md, 265.794721 ms at tol 1e-12).
    // A start from another problem's optimum is no optimum here, and pushes of 1e-9 pin it
    // to bounds it must leave: Ipopt's monotone barrier from 1e-7 then crawls, each step cut
    // short where the next bound is met (the bat's sweep: 13 to 35 iterations a point).
    const bool moved = !(startViolation(nlp) <= options_.warm_start.feasible);
    const double push = moved ? options_.warm_start.moved_push : options_.warm_start.push;
    app->Options()->SetStringValue("warm_start_init_point", "yes");
    for (const char* name : {"warm_start_bound_push", "warm_start_bound_frac", "warm_start_slack_bound_push",
                             "warm_start_slack_bound_frac", "warm_start_mult_bound_push"})
      app->Options()->SetNumericValue(name, push);
    if (moved) {
      app->Options()->SetStringValue("mu_strategy", "adaptive");
      app->Options()->SetStringValue("mu_oracle", "probing");
    }
    result.dual_start = moved ? DualStart::kMoved : DualStart::kAtOptimum;
  }
  for (const auto& [name, value] : options_.raw) {
    const std::string error = setRawOption(*app, name, value);
    if (!error.empty()) {
      result.status = SolverStatus::kInvalidOption;
      result.message = error;
      return result;
    }
  }
  // A raw nlp_scaling_method wins like any raw option: report what Ipopt will use, and
  // refuse user-scaling when there are no factors to give it.
  std::string method;
  app->Options()->GetStringValue("nlp_scaling_method", method, "");
  const bool user_scaling = method == "user-scaling";
  if (user_scaling && !proposed && !proposedScaling(nlp, factors)) {
    result.status = SolverStatus::kInvalidOption;
    result.message = "Ipopt option 'nlp_scaling_method=user-scaling' needs an NLP that proposes scale factors "
                     "(positive and finite); this one has none";
    return result;
  }
  result.scaling = scalingName(method);
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    result.status = SolverStatus::kInvalidOption;
    result.message = "Ipopt could not initialise with these options";
    return result;
  }

  Ipopt::SmartPtr<NlpAdapter> adapter = new NlpAdapter(nlp, exact, user_scaling ? &factors : nullptr, stop, duals);
  const auto start = std::chrono::steady_clock::now();
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::GetRawPtr(adapter));
  result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // Ipopt has one status for any callback's stop; ours is the only callback, so it is an interrupt.
  result.status = status == Ipopt::User_Requested_Stop && adapter->stopped() ? SolverStatus::kInterrupted : fromIpopt(status);
  result.message = statusMessage(result.status);
  result.z = adapter->finalPoint();
  result.lower_bound_multipliers = adapter->finalLowerBoundMultipliers();
  result.upper_bound_multipliers = adapter->finalUpperBoundMultipliers();
  result.constraint_multipliers = adapter->finalConstraintMultipliers();
  result.objective = adapter->finalObjective();
  if (Ipopt::IsValid(app->Statistics())) result.iterations = app->Statistics()->IterationCount();
  result.objective_evaluations = adapter->objectiveEvaluations();
  result.gradient_evaluations = adapter->gradientEvaluations();
  result.constraint_evaluations = adapter->constraintEvaluations();
  result.jacobian_evaluations = adapter->jacobianEvaluations();
  result.hessian_evaluations = adapter->hessianEvaluations();
  result.evaluation_time = adapter->evaluationSeconds();
  return result;
}

}  // namespace coopt
