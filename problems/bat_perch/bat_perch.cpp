#include "bat_perch/bat_perch.h"

#include <cmath>
#include <limits>
#include <memory>

#include "bat_perch/bat_drawing.h"
#include "bat_perch/bat_plant.h"
#include "coopt/manipulator_plant.h"

namespace coopt {
namespace bat_perch {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kGram = 1e-3;

// Guess: pitch linear from -pi/3 to -pi over 0.3 s, everything else zero, masses mid-range.
Trajectory initialGuess(const Box& mass_bounds, int knots) {
  Eigen::VectorXd start = Eigen::VectorXd::Zero(12), end = Eigen::VectorXd::Zero(12);
  start(0) = -kPi / 3.0;
  end(0) = -kPi;
  return linearGuess(knots, 0.3, start, end, 3, 0.5 * (mass_bounds.lower + mass_bounds.upper));
}

}  // namespace

TrajectoryProblem makeProblem() {
  TrajectoryProblem p;
  p.name = "bat_perch";
  p.description = "minimum-time inverted perch of the 6-DoF bat robot, link masses as design (thesis ch. 4)";
  const BatDynamics dynamics;
  p.plant = std::make_shared<ManipulatorPlant<BatDynamics>>(dynamics);
  // Side view drawn with the plant's own dimensions; first point the trunk CoM (fig. 4.3).
  p.drawing = [dynamics](const Eigen::VectorXd& x, const Eigen::VectorXd&) { return drawBat(dynamics, x); };

  // Table 4.1: q_y, b_x, b_z, q_fl, q_t, q_m, then six free rates.
  p.state_bounds.lower.resize(12);
  p.state_bounds.upper.resize(12);
  p.state_bounds.lower << -kInf, -0.2, -50.0, -kPi / 2, -kPi / 2, -0.04, -kInf, -kInf, -kInf, -kInf, -kInf, -kInf;
  p.state_bounds.upper << kPi / 10, 0.2, 0.0, kPi / 2, kPi / 2, 0.04, kInf, kInf, kInf, kInf, kInf, kInf;
  // Table 4.2: symmetric actuator limits s.
  Eigen::Vector3d s(0.036, 0.0002, 0.021);
  p.input_bounds = Box{-s, s};
  // Mass bounds of Table 4.1, grams to kilograms.
  p.param_bounds.lower = Eigen::Vector3d(10.0, 2.5, 10.0) * kGram;
  p.param_bounds.upper = Eigen::Vector3d(40.0, 10.0, 30.0) * kGram;
  p.min_duration = 0.01;
  p.max_duration = 2.0;
  p.min_step = 0.5e-3;
  p.max_step = 10e-3;

  // (4.9): q_y(0) = -pi/3, qd_y(0) = 0; q_y, b_x, b_z, bd_x, bd_z = (-pi, 0, 0, 0, 0) at t_f.
  p.initial.A.setZero(2, 12);
  p.initial.A(0, 0) = 1.0;
  p.initial.A(1, 6) = 1.0;
  p.initial.b = Eigen::Vector2d(-kPi / 3.0, 0.0);
  p.final.A.setZero(5, 12);
  const int final_states[5] = {0, 1, 2, 7, 8};
  for (int r = 0; r < 5; ++r) p.final.A(r, final_states[r]) = 1.0;
  p.final.b.setZero(5);
  p.final.b(0) = -kPi;

  p.running_cost = std::make_shared<AutoDiffRunningCost<ElapsedTime<12, 3>>>();  // l = 1
  p.cost_description = "minimum time t_f (l = 1, J_f = 0; eq. 4.10)";
  p.objective_name = "t_f";
  p.objective_unit = "s";
  p.objective_display_unit = "ms";
  p.objective_display_scale = 1e3;
  p.defaults.knots = 81;  // the thesis' N (Drake's num_time_samples)
  p.state_units = {"rad", "m", "m", "rad", "rad", "m", "rad/s", "m/s", "m/s", "rad/s", "rad/s", "m/s"};
  p.input_units = {"N m", "N m", "N"};
  p.param_units = {"kg", "kg", "kg"};
  p.headline_state = 0;        // pitch q_y, the thesis' fig. 4.5
  p.headline_tolerance = 1e-4; // rad
  // The tail rides its +-90 degree limit, and the Hermite cubic between two knots on the
  // limit crosses it by 1.5e-4 rad (9.5e-5 of pi/2) at 81 knots: the same order as the
  // 1e-4 rad the re-simulation is allowed, so the same tolerance, relative.
  p.bound_tolerance = 1e-4;
  p.headline_unit = "rad";
  p.param_unit = "g";
  p.param_display_scale = 1.0 / kGram;
  p.initial_guess = [masses = p.param_bounds](int knots) { return initialGuess(masses, knots); };
  // The thesis prints 266 ms (section 4.3), rounded to the millisecond.
  p.reference = {0.266, ReferenceKind::kPublished, 0.5e-3, "thesis section 4.3, masses (10, 10, 30) g"};
  return p;
}

}  // namespace bat_perch

namespace problems {
void register_bat_perch(ProblemRegistry& registry) {
  registry.add({"bat_perch", "minimum-time inverted perch of the 6-DoF bat robot with its link masses as design",
                &bat_perch::makeProblem});
}
}  // namespace problems
}  // namespace coopt
