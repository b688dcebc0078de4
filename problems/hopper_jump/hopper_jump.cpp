#include "hopper_jump/hopper_jump.h"

#include <cmath>
#include <memory>

#include "coopt/autodiff_plant.h"
#include "coopt/problem_terms.h"
#include "hopper_jump/hopper_jump_plant.h"

namespace coopt {
namespace hopper_jump {
namespace {

constexpr double kMotorLo = 0.05, kMotorHi = 2.0;  // kg: the optimum (0.599) well inside

// What both phases have: the states' bounds (the body never falls below the ground or
// climbs 5 m; never faster than 20 m/s), the design's bounds, units and display.
TrajectoryProblem phase(const std::string& name, std::shared_ptr<const Plant> plant) {
  TrajectoryProblem p;
  p.name = "hopper_jump." + name;
  p.plant = std::move(plant);
  p.state_bounds = Box{Eigen::Vector2d(0.0, -20.0), Eigen::Vector2d(5.0, 20.0)};
  p.param_bounds = Box{Eigen::VectorXd::Constant(1, kMotorLo), Eigen::VectorXd::Constant(1, kMotorHi)};
  p.state_units = {"m", "m/s"};
  p.param_units = {"kg"};
  p.param_unit = "kg";
  p.defaults.knots = 11;
  p.defaults.transcription = Transcription::kHermiteSimpson;
  p.headline_state = 0;
  p.headline_unit = "m";
  // Quadratic motion is exact on any mesh: 1e-7 m flags a wrong plant or link, not the mesh.
  p.headline_tolerance = 1e-7;
  return p;
}

}  // namespace

double apexHeight(double m) {
  const double v_before = std::sqrt(2.0 * kStroke * (kForcePerMass * m / kBodyMass - kGravity));
  const double v_after = kBodyMass * v_before / (kBodyMass + kFootMass + m);
  return kCrouchHeight + kStroke + v_after * v_after / (2.0 * kGravity);
}

double bestMotorMass() { return kBodyMass + kFootMass + 2.0 * kGravity * kBodyMass / kForcePerMass; }

CoDesignProblem makeProblem() {
  TrajectoryProblem push = phase("push", std::make_shared<AutoDiffPlant<PushDynamics>>());
  push.description = "the motor pushes the body from crouched, at rest, until the leg locks";
  push.input_bounds = Box{Eigen::VectorXd::Constant(1, 0.0), Eigen::VectorXd::Constant(1, kForcePerMass * kMotorHi)};
  push.input_units = {"N"};
  // Crouched is as low as the leg goes: without this bound the body would first sink (a
  // countermovement) to lengthen its stroke beyond d.
  push.state_bounds.lower(0) = kCrouchHeight;
  addPathConstraint(push, "force_limit", ForceLimit{}, -kInf, 0.0, "N");
  push.path_constraints.back().description = "u <= c m_a, the motor's force for its mass";
  push.initial = LinearKnotConstraint{Eigen::Matrix2d::Identity(), Eigen::Vector2d(kCrouchHeight, 0.0)};
  // The guard that ends the push: the leg at its full stroke.
  push.final = LinearKnotConstraint{Eigen::RowVector2d(1.0, 0.0), Eigen::VectorXd::Constant(1, kCrouchHeight + kStroke)};
  push.min_duration = 1e-3;
  push.max_duration = 1.0;
  push.objective_name = "J";  // the push costs nothing itself; the flight's apex is the objective
  // Guess: up the stroke in a round 0.05 s at a steady 2 m/s, half the largest force, a light
  // motor: it knows the stroke, not the answer.
  push.initial_guess = [](int knots) {
    Trajectory g = linearGuess(knots, 0.05, Eigen::Vector2d(kCrouchHeight, 2.0),
                               Eigen::Vector2d(kCrouchHeight + kStroke, 2.0), 1, Eigen::VectorXd::Constant(1, 0.3));
    g.u.setConstant(0.5 * kForcePerMass * 0.3);
    return g;
  };

  TrajectoryProblem flight = phase("flight", std::make_shared<AutoDiffPlant<FlightDynamics>>());
  flight.description = "body, foot and motor fly together from lift-off to the apex";
  flight.input_bounds = Box{Eigen::VectorXd(0), Eigen::VectorXd(0)};
  flight.initial = LinearKnotConstraint{Eigen::MatrixXd(0, 2), Eigen::VectorXd(0)};  // the link sets it
  flight.final = LinearKnotConstraint{Eigen::RowVector2d(0.0, 1.0), Eigen::VectorXd::Zero(1)};  // the apex
  flight.min_duration = 1e-3;
  flight.max_duration = 2.0;
  addMayerCost(flight, "apex", MinusApex{}, 1.0, "minus the apex height -y(t_f)");
  flight.cost_description = "minus the apex height, -y(t_f)";
  flight.objective_name = "-apex";
  flight.objective_unit = "m";
  flight.objective_display_unit = "m";
  // Guess: from the locked leg up a round 0.3 m in 0.3 s, slowing from 2 m/s to rest.
  flight.initial_guess = [](int knots) {
    return linearGuess(knots, 0.3, Eigen::Vector2d(kCrouchHeight + kStroke, 2.0),
                       Eigen::Vector2d(kCrouchHeight + kStroke + 0.3, 0.0), 0, Eigen::VectorXd::Constant(1, 0.3));
  };

  CoDesignProblem m;
  m.name = "hopper_jump";
  m.description = "the highest jump of a leg whose motor mass is the design: push, lift-off impact, flight";
  m.tasks = {{"push", push, 1.0}, {"flight", flight, 1.0}};
  m.links = {makePhaseLink("lift_off", LiftOff{}, "y+ = y-, v+ = M v- / (M + m_f + m_a): the foot jerked along")};
  return m;
}

}  // namespace hopper_jump

namespace problems {
void register_hopper_jump(ProblemRegistry& registry) {
  registry.addTasks(MultiTaskEntry{"hopper_jump",
                                   "highest jump of a two-phase leg (push, lift-off impact, flight), motor mass as design",
                                   &hopper_jump::makeProblem});
}
}  // namespace problems
}  // namespace coopt
