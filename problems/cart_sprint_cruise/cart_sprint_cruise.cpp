#include "cart_sprint_cruise/cart_sprint_cruise.h"

#include <cmath>
#include <memory>

#include "cart_sprint_cruise/cart_sprint_cruise_plant.h"
#include "coopt/autodiff_plant.h"
#include "coopt/problem_terms.h"

namespace coopt {
namespace cart_sprint_cruise {
namespace {

// What both tasks have: the plant, rest to rest over d, the motor's limit, the design's bounds.
TrajectoryProblem task(const std::string& name, const std::string& description) {
  TrajectoryProblem p;
  p.name = "cart_sprint_cruise." + name;
  p.description = description;
  p.plant = std::make_shared<AutoDiffPlant<MotorCartDynamics>>();
  // Never active: the sprint's top speed with the biggest motor, sqrt(c s_hi d / (m_0 + s_hi)) < 3 m/s.
  p.state_bounds = Box{Eigen::Vector2d(-kDistance, -10.0), Eigen::Vector2d(2.0 * kDistance, 10.0)};
  const double f_max = kForcePerMass * kMotorHi;
  p.input_bounds = Box{Eigen::VectorXd::Constant(1, -f_max), Eigen::VectorXd::Constant(1, f_max)};
  p.param_bounds = Box{Eigen::VectorXd::Constant(1, kMotorLo), Eigen::VectorXd::Constant(1, kMotorHi)};
  addPathConstraint(p, "motor_limit", MotorLimit{}, -kInf, 0.0, "N");
  p.path_constraints.back().description = "|F| <= c s, the motor's force for its mass";
  p.initial = LinearKnotConstraint{Eigen::Matrix2d::Identity(), Eigen::Vector2d::Zero()};
  p.final = LinearKnotConstraint{Eigen::Matrix2d::Identity(), Eigen::Vector2d(kDistance, 0.0)};
  p.state_units = {"m", "m/s"};
  p.input_units = {"N"};
  p.param_units = {"kg"};
  p.param_unit = "kg";
  p.headline_state = 0;
  p.headline_unit = "m";
  p.headline_tolerance = 1e-6;  // cubic motion under a first-order-hold force: exact (mass_rail.cpp)
  p.defaults.knots = 21;
  return p;
}

}  // namespace

double sprintTime(double s) { return 2.0 * std::sqrt(kDistance * (kCartMass + s) / (kForcePerMass * s)); }

double cruiseEffort(double s) {
  const double m = kCartMass + s;
  return 12.0 * kDistance * kDistance * m * m / (kCruiseTime * kCruiseTime * kCruiseTime);
}

CoDesignProblem makeProblem(TaskCombination combination) {
  TrajectoryProblem sprint = task("sprint", "rest to rest over d in least time");
  sprint.running_cost = std::make_shared<AutoDiffRunningCost<ElapsedTime<2, 1>>>();
  sprint.objective_name = "t_f";
  sprint.objective_unit = sprint.objective_display_unit = "s";
  sprint.min_duration = 0.1;
  sprint.max_duration = 10.0;
  // Guess: a steady crawl over 2 s with no force, the motor mid-range; not the bang-bang.
  sprint.initial_guess = [](int knots) {
    return linearGuess(knots, 2.0, Eigen::Vector2d::Zero(), Eigen::Vector2d(kDistance, 0.0), 1,
                       Eigen::VectorXd::Constant(1, 0.5 * (kMotorLo + kMotorHi)));
  };

  TrajectoryProblem cruise = task("cruise", "rest to rest over d in the fixed time T with least effort");
  cruise.running_cost = std::make_shared<AutoDiffRunningCost<InputSquared<2, 1>>>();
  cruise.defaults.quadrature = CostQuadrature::kCollocation;  // Simpson with the midpoint: exact for F^2
  cruise.objective_name = "E";
  cruise.objective_unit = cruise.objective_display_unit = "N^2 s";
  cruise.min_duration = cruise.max_duration = kCruiseTime;
  cruise.initial_guess = [](int knots) {
    return linearGuess(knots, kCruiseTime, Eigen::Vector2d::Zero(), Eigen::Vector2d(kDistance, 0.0), 1,
                       Eigen::VectorXd::Constant(1, 0.5 * (kMotorLo + kMotorHi)));
  };

  CoDesignProblem m;
  m.name = "cart_sprint_cruise";
  m.description = "one motor for a cart that must sprint and cruise: a bigger motor sprints faster and cruises dearer";
  m.tasks = {{"sprint", sprint, 1.0}, {"cruise", cruise, 1.0}};
  m.combination = combination;
  return m;
}

}  // namespace cart_sprint_cruise

namespace problems {
void register_cart_sprint_cruise(ProblemRegistry& registry) {
  registry.addTasks(MultiTaskEntry{"cart_sprint_cruise",
                                   "one motor for two tasks that want opposite motors (a Pareto front in closed form)",
                                   [] { return cart_sprint_cruise::makeProblem(); }});
}
}  // namespace problems
}  // namespace coopt
