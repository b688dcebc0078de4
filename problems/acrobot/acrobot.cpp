#include "acrobot/acrobot.h"

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "acrobot/acrobot_plant.h"
#include "coopt/autodiff_plant.h"

namespace coopt {
namespace acrobot {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Link 2 from its tip (first: the traced point) to the elbow, then link 1 to the fixed
// pivot at the origin. Angles from hanging straight down, counter-clockwise (Tedrake ch. 3):
// elbow = l1 (sin q1, -cos q1), tip = elbow + l2 (sin(q1 + q2), -cos(q1 + q2)), the
// positions whose heights give the potential energy of acrobot_plant.h.
std::vector<Body> drawAcrobot(const Eigen::VectorXd& x, double l1, double l2) {
  const Eigen::Vector2d elbow = l1 * Eigen::Vector2d(std::sin(x(0)), -std::cos(x(0)));
  const Eigen::Vector2d tip = elbow + l2 * Eigen::Vector2d(std::sin(x(0) + x(1)), -std::cos(x(0) + x(1)));
  return {Body{"link2", {tip, elbow}, false}, Body{"link1", {elbow, Eigen::Vector2d::Zero()}, false}};
}

}  // namespace

TrajectoryProblem makeProblem() {
  TrajectoryProblem p;
  p.name = "acrobot";
  p.description = "acrobot swing-up, minimum integral of tau^2 in 2 s, link-2 length as design (Spong 1994)";
  const AcrobotDynamics dynamics;
  p.plant = std::make_shared<AutoDiffPlant<AcrobotDynamics>>(dynamics);
  p.drawing = [l1 = dynamics.l1](const Eigen::VectorXd& x, const Eigen::VectorXd& params) {
    return drawAcrobot(x, l1, params(0));
  };

  // The links may turn freely. T = 2 s is short enough for an open-loop replay of the plan
  // to stay within 1e-3 rad; at 4 s (|tau| <= 10 N m) the swing-up pumps longer near the
  // unstable top and the replay deviated 0.04 rad even at 321 knots. The torque limit does not bind at the
  // optimum (|tau| peaks near 20 N m) but keeps Ipopt away from violent swings: with
  // 50 N m some meshes stalled in a local minimum that saturates it.
  p.state_bounds.lower = Eigen::Vector4d::Constant(-kInf);
  p.state_bounds.upper = Eigen::Vector4d::Constant(kInf);
  p.input_bounds = Box{Eigen::VectorXd::Constant(1, -kMaxTorque), Eigen::VectorXd::Constant(1, kMaxTorque)};
  p.param_bounds = Box{Eigen::VectorXd::Constant(1, kMinLink2), Eigen::VectorXd::Constant(1, kMaxLink2)};
  p.min_duration = p.max_duration = kDuration;

  // Hanging at rest to upright at rest (Tedrake ch. 3: the goal is x = [pi, 0, 0, 0]).
  p.initial = LinearKnotConstraint{Eigen::Matrix4d::Identity(), Eigen::Vector4d::Zero()};
  p.final = LinearKnotConstraint{Eigen::Matrix4d::Identity(), Eigen::Vector4d(kPi, 0.0, 0.0, 0.0)};
  p.running_cost = std::make_shared<AutoDiffRunningCost<InputSquared<4, 1>>>();

  // 121 knots: the elbow's open-loop replay deviates 1.7e-4 rad at the optimum (3.9e-4 with
  // l2 fixed at 2 m); 81 knots give 9e-4 rad, 61 give 2.8e-3 and fail.
  p.defaults.knots = 121;
  p.defaults.quadrature = CostQuadrature::kCollocation;  // exact for u^2 of a linear hold
  p.state_units = {"rad", "rad", "rad/s", "rad/s"};
  p.input_units = {"N m"};
  p.param_units = {"m"};
  p.headline_state = 1;  // the elbow: its replay deviates ~7x more than the shoulder's
  p.headline_tolerance = 1e-3;
  p.headline_unit = "rad";
  p.param_unit = "m";
  // The shoulder angle linear from 0 to pi, the elbow straight, rates and torque zero, l2
  // mid-range (the nominal 2 m): the pumping swing of the answer is nowhere in it.
  p.initial_guess = [lengths = p.param_bounds](int knots) {
    return linearGuess(knots, kDuration, Eigen::Vector4d::Zero(), Eigen::Vector4d(kPi, 0.0, 0.0, 0.0), 1,
                       0.5 * (lengths.lower + lengths.upper));
  };
  return p;
}

}  // namespace acrobot

namespace problems {
void register_acrobot(ProblemRegistry& registry) {
  registry.add({"acrobot", "Spong's acrobot swing-up (min integral of tau^2, 2 s) with link 2's length as design",
                &acrobot::makeProblem});
}
}  // namespace problems
}  // namespace coopt
