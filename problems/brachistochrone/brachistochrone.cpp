#include "brachistochrone/brachistochrone.h"

#include <cmath>
#include <memory>
#include <vector>

#include "brachistochrone/brachistochrone_plant.h"
#include "coopt/autodiff_plant.h"

namespace coopt {
namespace brachistochrone {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kBeadSide = 0.03;  // for the drawing only [m]

// The bead as a small square centred at (x, -eta h) (y is down in the plant, up here). Its
// points start at the centre (the traced point) and run out to the right side before
// going round the corners and back, which adds no area. Then the end line x = D, from the
// start's height down to the deepest the state bounds allow (eta_max h).
std::vector<Body> drawBrachistochrone(const Eigen::VectorXd& x, double h, double eta_max) {
  const Eigen::Vector2d c(x(0), -x(1) * h);
  const double s = kBeadSide / 2;
  auto at = [&](double dx, double dy) -> Eigen::Vector2d { return c + Eigen::Vector2d(dx, dy); };
  return {Body{"bead", {c, at(s, 0), at(s, s), at(-s, s), at(-s, -s), at(s, -s), at(s, 0), c}, true},
          Body{"target", {{kDistance, 0.0}, {kDistance, -eta_max * h}}, false}};
}

// Guess: the straight chute to (D, h) with h mid-range, states linear between the ends
// and the end speed from energy, v = sqrt(2 g h). Its duration is the straight chute's,
// L sqrt(2 / (g h)) with L its length; nothing here knows the cycloid.
Trajectory initialGuess(int knots) {
  const double h = 0.5 * (kDropLo + kDropHi);
  const double length = std::hypot(kDistance, h);
  Trajectory g = linearGuess(knots, length * std::sqrt(2.0 / (kGravity * h)), Eigen::Vector3d::Zero(),
                             Eigen::Vector3d(kDistance, 1.0, std::sqrt(2.0 * kGravity * h)), 1,
                             Eigen::VectorXd::Constant(1, h));
  g.u.setConstant(std::atan2(h, kDistance));  // the chute's slope
  return g;
}

}  // namespace

TrajectoryProblem makeProblem() {
  TrajectoryProblem p;
  p.name = "brachistochrone";
  p.description = "fastest frictionless slide to the line x = D, the end point's drop as design (Bernoulli 1696)";
  p.plant = std::make_shared<AutoDiffPlant<BrachistochroneDynamics>>(BrachistochroneDynamics{kGravity});

  // theta in [-pi/2, pi/2]: the bead never turns back, so x' >= 0 and x stays in [0, D].
  // Energy gives v = sqrt(2 g y) >= 0. Over the drop bounds the cycloid dips at most to
  // 1.8 h (h = 0.2 m, past its lowest point) and 2 m deep (h = 2 m, v = 6.3 m/s), so
  // eta <= 3 and v <= 12 m/s never bind at the optimum of any admissible h.
  p.state_bounds = Box{Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(kDistance, 3.0, 12.0)};
  p.input_bounds = Box{Eigen::VectorXd::Constant(1, -kPi / 2), Eigen::VectorXd::Constant(1, kPi / 2)};
  p.param_bounds = Box{Eigen::VectorXd::Constant(1, kDropLo), Eigen::VectorXd::Constant(1, kDropHi)};
  // The cycloid times over the drop bounds lie in [0.57, 0.70] s.
  p.min_duration = 0.05;
  p.max_duration = 5.0;

  // At rest at the origin; at t_f on x = D with the drop done (eta = 1), speed free.
  p.initial = LinearKnotConstraint{Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()};
  p.final.A.setZero(2, 3);
  p.final.A(0, 0) = 1.0;
  p.final.A(1, 1) = 1.0;
  p.final.b = Eigen::Vector2d(kDistance, 1.0);

  p.running_cost = std::make_shared<AutoDiffRunningCost<ElapsedTime<3, 1>>>();  // minimum time
  p.objective_name = "t_f";
  p.objective_unit = "s";
  p.objective_display_unit = "s";
  // On the cycloid theta = pi/2 - phi/2 is linear in time, which first-order hold holds
  // exactly; what remains is Hermite-Simpson's fourth-order state error. l = 1 makes the
  // quadrature irrelevant.
  p.defaults.knots = 21;
  p.state_units = {"m", "1", "m/s"};
  p.input_units = {"rad"};
  p.param_units = {"m"};
  // The re-simulated x deviates 4e-7 m at 21 knots, 7e-6 m at 11 and 1e-4 m at 6 (fourth
  // order); 1e-5 m passes the default 23x over and fails any mesh of 10 knots or fewer.
  p.headline_state = 0;
  p.headline_tolerance = 1e-5;
  p.headline_unit = "m";
  p.param_unit = "m";
  p.param_display_scale = 1.0;
  p.drawing = [eta_max = p.state_bounds.upper(1)](const Eigen::VectorXd& x, const Eigen::VectorXd& params) {
    return drawBrachistochrone(x, params(0), eta_max);
  };
  p.initial_guess = &initialGuess;
  p.reference = {std::sqrt(kPi * kDistance / kGravity), ReferenceKind::kExact, 0.0,  // see brachistochrone.h
                 "cycloid to its lowest point: t* = sqrt(pi D / g)"};
  return p;
}

}  // namespace brachistochrone

namespace problems {
void register_brachistochrone(ProblemRegistry& registry) {
  registry.add({"brachistochrone", "fastest frictionless slide to a vertical line, the end point's drop as design",
                &brachistochrone::makeProblem});
}
}  // namespace problems
}  // namespace coopt
