#include "coopt/augmented_problem.h"

#include <utility>

#include "coopt/augmented_plant.h"
#include "block_rotation.h"
#include "padded_costs.h"

namespace coopt {
namespace {

Box stack(const Box& a, const Box& b) {
  Box out;
  out.lower.resize(a.lower.size() + b.lower.size());
  out.upper.resize(a.upper.size() + b.upper.size());
  out.lower << a.lower, b.lower;
  out.upper << a.upper, b.upper;
  return out;
}

LinearKnotConstraint pad(const LinearKnotConstraint& c, int extra) {
  LinearKnotConstraint out;
  out.A.setZero(c.A.rows(), c.A.cols() + extra);
  out.A.leftCols(c.A.cols()) = c.A;
  out.b = c.b;
  return out;
}

}  // namespace

TrajectoryProblem augmentProblem(const TrajectoryProblem& problem) {
  validate(problem);
  const int np = problem.plant->numParams();
  TrajectoryProblem out = problem;
  out.plant = std::make_shared<AugmentedPlant>(problem.plant);
  out.state_bounds = stack(problem.state_bounds, problem.param_bounds);
  out.param_bounds = Box{Eigen::VectorXd(0), Eigen::VectorXd(0)};
  out.initial = pad(problem.initial, np);
  out.final = pad(problem.final, np);
  if (problem.running_cost)
    out.running_cost = std::make_shared<detail::PaddedRunningCost>(problem.running_cost, np);
  if (problem.final_cost) out.final_cost = std::make_shared<detail::PaddedFinalCost>(problem.final_cost, np);
  // The guess stays in the problem's own terms; PhaseCollocation::pack adds the copies.
  return out;
}

}  // namespace coopt
