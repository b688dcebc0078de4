#include "cart_pole/cart_pole.h"

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "cart_pole/cart_pole_plant.h"
#include "coopt/autodiff_plant.h"

namespace coopt {
namespace cart_pole {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDuration = 2.0;  // T [s]
constexpr double kDistance = 1.0;  // d [m]
constexpr double kCartWidth = 0.2, kCartHeight = 0.1;  // for the drawing only [m]

// The pole from its tip (first: the traced point) to the pivot on the cart, the cart as a
// rectangle centred on the pivot, and the track over the cart's bounds. With q2 = 0
// hanging, the tip is at (q1 + l sin q2, -l cos q2), the position whose kinetic and
// potential energy are the Lagrangian's of cart_pole_plant.h.
std::vector<Body> drawCartPole(const Eigen::VectorXd& x, double l, double track_lo, double track_hi) {
  const Eigen::Vector2d pivot(x(0), 0.0), tip = pivot + l * Eigen::Vector2d(std::sin(x(1)), -std::cos(x(1)));
  const double w = kCartWidth / 2, h = kCartHeight / 2;
  auto at = [&](double dx, double dy) -> Eigen::Vector2d { return pivot + Eigen::Vector2d(dx, dy); };
  return {Body{"pole", {tip, pivot}, false},
          Body{"cart", {at(-w, -h), at(w, -h), at(w, h), at(-w, h), at(-w, -h)}, true},
          Body{"track", {{track_lo - w, -h}, {track_hi + w, -h}}, false}};
}

}  // namespace

TrajectoryProblem makeProblem() {
  TrajectoryProblem p;
  p.name = "cart_pole";
  p.description = "cart-pole swing-up, minimum integral of u^2 in 2 s, pole length as design (Kelly 2017, sec. 6)";
  p.plant = std::make_shared<AutoDiffPlant<CartPoleDynamics>>();

  // Kelly (2017) section 6: |q1| <= d_max = 2 m, |u| <= u_max = 20 N; the pole may turn freely.
  p.state_bounds.lower = Eigen::Vector4d(-2.0, -kInf, -kInf, -kInf);
  p.state_bounds.upper = Eigen::Vector4d(2.0, kInf, kInf, kInf);
  p.input_bounds = Box{Eigen::VectorXd::Constant(1, -20.0), Eigen::VectorXd::Constant(1, 20.0)};
  // +-10 % around Kelly's 0.5 m. Shorter than ~0.4 m another swing pattern takes over.
  p.param_bounds = Box{Eigen::VectorXd::Constant(1, kMinPoleLength), Eigen::VectorXd::Constant(1, kMaxPoleLength)};
  p.min_duration = p.max_duration = kDuration;

  // Rest at (0, 0) to rest at (d, pi).
  p.initial = LinearKnotConstraint{Eigen::Matrix4d::Identity(), Eigen::Vector4d::Zero()};
  p.final = LinearKnotConstraint{Eigen::Matrix4d::Identity(), Eigen::Vector4d(kDistance, kPi, 0.0, 0.0)};
  p.running_cost = std::make_shared<AutoDiffRunningCost<InputSquared<4, 1>>>();

  // 81 knots: the pole's open-loop replay deviates 2.2e-4 rad at the optimum (1.2e-4 at
  // l = 0.5 m); 61 knots give 7e-4 rad and 41 give 3.9e-3 rad, which fails.
  p.defaults.knots = 81;
  // Simpson integrates u^2 of the piecewise-linear force exactly; the trapezoid overestimates
  // it by O(h^2) (by 0.26 at 81 knots).
  p.defaults.quadrature = CostQuadrature::kCollocation;
  p.state_units = {"m", "rad", "m/s", "rad/s"};
  p.input_units = {"N"};
  p.param_units = {"m"};
  p.headline_state = 1;  // the pole angle: the largest angular deviation, near the unstable top
  p.headline_tolerance = 1e-3;
  p.headline_unit = "rad";
  p.param_unit = "m";
  // Positions linear between the boundary values, rates and force zero, the pole length
  // mid-range (Kelly's 0.5 m). Nothing here knows the answer.
  p.drawing = [lo = p.state_bounds.lower(0), hi = p.state_bounds.upper(0)](const Eigen::VectorXd& x,
                                                                        const Eigen::VectorXd& params) {
    return drawCartPole(x, params(0), lo, hi);
  };
  p.initial_guess = [lengths = p.param_bounds](int knots) {
    return linearGuess(knots, kDuration, Eigen::Vector4d::Zero(), Eigen::Vector4d(kDistance, kPi, 0.0, 0.0), 1,
                       0.5 * (lengths.lower + lengths.upper));
  };
  return p;
}

}  // namespace cart_pole

namespace problems {
void register_cart_pole(ProblemRegistry& registry) {
  registry.add({"cart_pole", "Kelly's cart-pole swing-up (min integral of u^2, 2 s) with the pole length as design",
                &cart_pole::makeProblem});
}
}  // namespace problems
}  // namespace coopt
