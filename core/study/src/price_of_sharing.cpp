#include "coopt/study/price_of_sharing.h"

#include <stdexcept>
#include <string>

namespace coopt::study {

TrajectoryProblem withFixedDesign(TrajectoryProblem problem, const Eigen::VectorXd& params) {
  if (params.size() != problem.param_bounds.lower.size())
    throw std::invalid_argument("problem '" + problem.name + "': a design of " + std::to_string(params.size()) +
                                " values for " + std::to_string(problem.param_bounds.lower.size()) + " parameters");
  problem.param_bounds.lower = params;
  problem.param_bounds.upper = params;
  return problem;
}

std::vector<SharingPrice> priceOfSharing(const CoDesignProblem& problem, const ProgramReport& shared,
                                         const SolveOptions& options, const RefinementOptions* refine) {
  std::vector<SharingPrice> prices;
  for (size_t k = 0; k < problem.tasks.size(); ++k) {
    const SolveReport alone = refine ? refineMesh(SolveSetup{problem.tasks[k].problem, options}, *refine)
                                     : solve(problem.tasks[k].problem, options);
    SharingPrice p;
    p.task = problem.tasks[k].name;
    p.shared = k < shared.tasks.size() ? shared.tasks[k].report.solver.objective : 0.0;
    p.own = alone.solver.objective;
    p.own_params = alone.trajectory.p;
    p.own_good = alone.good();
    prices.push_back(std::move(p));
  }
  return prices;
}

}  // namespace coopt::study
