#include "mass_rail/mass_rail.h"

#include <cmath>

#include <memory>
#include <vector>

#include "coopt/autodiff_plant.h"
#include "mass_rail/mass_rail_plant.h"

namespace coopt {
namespace mass_rail {
namespace {

constexpr double kCartWidth = 0.2, kCartHeight = 0.1;  // for the drawing only [m]

// The cart as a rectangle centred at (q, 0). Its points start at the centre (the traced
// point) and run out to the front face before going round the corners and back, which
// adds no area. Then the rail under it over the position bounds, and a mark at the goal
// q = d as tall as the cart.
std::vector<Body> drawMassRail(const Eigen::VectorXd& x, double rail_lo, double rail_hi) {
  const Eigen::Vector2d c(x(0), 0.0);
  const double w = kCartWidth / 2, h = kCartHeight / 2;
  auto at = [&](double dx, double dy) -> Eigen::Vector2d { return c + Eigen::Vector2d(dx, dy); };
  return {Body{"cart", {c, at(w, 0), at(w, h), at(-w, h), at(-w, -h), at(w, -h), at(w, 0), c}, true},
          Body{"rail", {{rail_lo - w, -h}, {rail_hi + w, -h}}, false},
          Body{"target", {{kDistance, -h}, {kDistance, h}}, false}};
}

// Guess: q linear from 0 to d over a round 2 s, at rest, no force, mass mid-range. It
// knows nothing of the bang-bang answer.
Trajectory initialGuess(int knots) {
  return linearGuess(knots, 2.0, Eigen::Vector2d::Zero(), Eigen::Vector2d(kDistance, 0.0), 1,
                     Eigen::VectorXd::Constant(1, 0.5 * (kMassLo + kMassHi)));
}

}  // namespace

TrajectoryProblem makeProblem() {
  TrajectoryProblem p;
  p.name = "mass_rail";
  p.description = "minimum-time rest-to-rest move of a cart on a rail, its mass as design";
  p.plant = std::make_shared<AutoDiffPlant<MassRailDynamics>>();

  // The rail: the cart need not overshoot, so one d either side of the move is never
  // active. Speed: even accelerating the lightest cart over the whole rail gives
  // sqrt(2 (F_max / m_lo) 3d) < 4 m/s, so +-5 m/s is never active either.
  p.state_bounds = Box{Eigen::Vector2d(-kDistance, -5.0), Eigen::Vector2d(2.0 * kDistance, 5.0)};
  p.input_bounds = Box{Eigen::VectorXd::Constant(1, -kMaxForce), Eigen::VectorXd::Constant(1, kMaxForce)};
  p.param_bounds = Box{Eigen::VectorXd::Constant(1, kMassLo), Eigen::VectorXd::Constant(1, kMassHi)};
  // t* ranges over [1.41, 2.83] s across the mass bounds; these bracket it widely.
  p.min_duration = 0.1;
  p.max_duration = 10.0;

  // Rest to rest: (q, v) = (0, 0) at t = 0 and (d, 0) at t_f.
  p.initial = LinearKnotConstraint{Eigen::Matrix2d::Identity(), Eigen::Vector2d(0.0, 0.0)};
  p.final = LinearKnotConstraint{Eigen::Matrix2d::Identity(), Eigen::Vector2d(kDistance, 0.0)};

  p.running_cost = std::make_shared<AutoDiffRunningCost<ElapsedTime<2, 1>>>();  // minimum time
  p.objective_name = "t_f";
  p.objective_unit = "s";
  p.objective_display_unit = "s";
  // 21 knots: t_f within ~1e-3 of t* (the FOH switch ramp, see the test). With l = 1 the
  // trapezoid and Simpson quadratures are the same, so the default trapezoid stays.
  p.defaults.knots = 21;
  p.state_units = {"m", "m/s"};
  p.input_units = {"N"};
  p.param_units = {"kg"};
  // With a first-order-hold force the exact motion is cubic in each interval, which
  // Hermite-Simpson represents exactly: on ANY mesh the re-simulated position agrees to
  // Ipopt's residual (~3e-8 m), so no mesh is too coarse for this check; 1e-6 m (30x
  // margin) flags a wrong plant, replay or unconverged solve instead.
  p.headline_state = 0;
  p.headline_tolerance = 1e-6;
  p.headline_unit = "m";
  p.param_unit = "kg";
  p.param_display_scale = 1.0;
  p.drawing = [lo = p.state_bounds.lower(0), hi = p.state_bounds.upper(0)](const Eigen::VectorXd& x,
                                                                        const Eigen::VectorXd&) {
    return drawMassRail(x, lo, hi);
  };
  p.initial_guess = &initialGuess;
  p.reference = {2.0 * std::sqrt(kDistance * kMassLo / kMaxForce), ReferenceKind::kExact, 0.0,  // see mass_rail.h
                 "bang-bang, lightest cart: t* = 2 sqrt(d m_lo / F_max)"};
  return p;
}

}  // namespace mass_rail

namespace problems {
void register_mass_rail(ProblemRegistry& registry) {
  registry.add({"mass_rail", "minimum-time rest-to-rest cart on a rail with its mass as design",
                &mass_rail::makeProblem});
}
}  // namespace problems
}  // namespace coopt
