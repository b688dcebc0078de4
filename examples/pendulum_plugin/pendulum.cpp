// A pendulum swing-up whose length is a design parameter: the smallest complete coopt
// plugin. Point mass m on a massless rod of length l with viscous damping b at the pivot:
//   m l^2 theta'' = u - b theta' - m g l sin(theta).
// Task: from hanging at rest (theta = 0) to upright at rest (theta = pi) in T = 1.5 s with
// |u| <= 8 N m, minimising the integral of u^2; l is free in [0.3, 1.0] m.
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <coopt/autodiff_plant.h>
#include <coopt/cost.h>
#include <coopt/plugin.h>

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Pendulum {
  static constexpr int kStates = 2, kInputs = 1, kParams = 1;
  double mass = 1.0, damping = 0.1, gravity = 9.81;
  std::vector<std::string> stateNames() const { return {"theta", "omega"}; }
  std::vector<std::string> inputNames() const { return {"torque"}; }
  std::vector<std::string> paramNames() const { return {"length"}; }
  template <typename T>
  void operator()(const T* x, const T* u, const T* p, T* xdot) const {
    const T& l = p[0];
    xdot[0] = x[1];
    xdot[1] = (u[0] - damping * x[1] - mass * gravity * l * sin(x[0])) / (mass * l * l);
  }
};

coopt::TrajectoryProblem makePendulum() {
  const double inf = std::numeric_limits<double>::infinity();
  coopt::TrajectoryProblem p;
  p.name = "pendulum_swing_up";
  p.description = "pendulum swing-up in 1.5 s, minimum integral of torque^2, rod length as design (example plugin)";
  p.plant = std::make_shared<coopt::AutoDiffPlant<Pendulum>>();
  p.state_bounds = {Eigen::Vector2d(-2 * kPi, -inf), Eigen::Vector2d(2 * kPi, inf)};
  p.input_bounds = {Eigen::VectorXd::Constant(1, -8.0), Eigen::VectorXd::Constant(1, 8.0)};
  p.param_bounds = {Eigen::VectorXd::Constant(1, 0.3), Eigen::VectorXd::Constant(1, 1.0)};
  p.min_duration = p.max_duration = 1.5;
  p.initial = {Eigen::Matrix2d::Identity(), Eigen::Vector2d(0.0, 0.0)};
  p.final = {Eigen::Matrix2d::Identity(), Eigen::Vector2d(kPi, 0.0)};
  p.running_cost = std::make_shared<coopt::AutoDiffRunningCost<coopt::InputSquared<2, 1>>>();
  p.cost_description = "minimum integral of torque^2 over 1.5 s";
  p.defaults.knots = 41;
  p.defaults.quadrature = coopt::CostQuadrature::kCollocation;  // exact for piecewise-linear u
  p.state_units = {"rad", "rad/s"};
  p.input_units = {"N m"};
  p.param_units = {"m"};
  p.headline_state = 0;
  p.headline_tolerance = 1e-3;
  p.headline_unit = "rad";
  p.param_unit = "m";
  // The rod from the bob (first: the traced point) to the pivot at the origin; theta from
  // hanging straight down, counter-clockwise: bob = l (sin theta, -cos theta).
  p.drawing = [](const Eigen::VectorXd& x, const Eigen::VectorXd& params) {
    const Eigen::Vector2d bob = params(0) * Eigen::Vector2d(std::sin(x(0)), -std::cos(x(0)));
    return std::vector<coopt::Body>{{"rod", {bob, Eigen::Vector2d::Zero()}, false}};
  };
  p.initial_guess = [](int knots) {  // theta linear from 0 to pi, at rest, no torque, l mid-range
    return coopt::linearGuess(knots, 1.5, Eigen::Vector2d::Zero(), Eigen::Vector2d(kPi, 0.0), 1,
                              Eigen::VectorXd::Constant(1, 0.65));
  };
  return p;
}

void registerPendulum(coopt::ProblemRegistry& registry) {
  registry.add({"pendulum_swing_up", "pendulum swing-up with its rod length as design (example plugin)",
                &makePendulum});
}

}  // namespace

COOPT_PLUGIN(registerPendulum)
