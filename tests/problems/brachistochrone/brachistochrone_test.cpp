// The brachistochrone end to end against the cycloid (brachistochrone/brachistochrone.h):
// x = r (phi - sin phi), y = r (1 - cos phi), t = phi_f sqrt(r / g), solved here for the
// end point, and, with the drop free, the best drop found from that closed form.
#include "brachistochrone/brachistochrone.h"

#include <cmath>

#include <gtest/gtest.h>

#include "study/solve_with.h"

namespace coopt {
namespace {

using brachistochrone::kDistance;
using brachistochrone::kGravity;
constexpr double kPi = 3.14159265358979323846;

// Cycloid time to (D, h): (1 - cos phi) / (phi - sin phi) falls monotonically from +inf to
// 0 on (0, 2 pi), so bisection for h / D finds phi_f; r follows from y(phi_f) = h.
double cycloidTime(double h) {
  double lo = 1e-9, hi = 2.0 * kPi;
  for (int i = 0; i < 100; ++i) {
    const double phi = 0.5 * (lo + hi);
    if ((1.0 - std::cos(phi)) / (phi - std::sin(phi)) > h / kDistance) lo = phi; else hi = phi;
  }
  const double phi = 0.5 * (lo + hi), r = h / (1.0 - std::cos(phi));
  return phi * std::sqrt(r / kGravity);
}

study::SolveReport solveWithDrop(double lo, double hi, int knots) {
  TrajectoryProblem p = brachistochrone::makeProblem();
  p.param_bounds.lower.setConstant(lo);
  p.param_bounds.upper.setConstant(hi);
  CollocationOptions options = p.defaults;
  options.knots = knots;
  return solveWith(p, options, IpoptOptions{});
}

// Hermite-Simpson is fourth order and first-order hold holds the cycloid's linear
// theta(t) exactly, so t_f converges like h^4: measured 1.3e-6 relative at 11 knots, 8e-8
// at 21 (h = 0.3 m, the worst of the cases here). 1e-6 holds 21 knots with a 12x margin
// and fails 11; a second-order error would be ~(1/20)^2 = 2.5e-3.
constexpr double kTimeTolerance = 1e-6;

bool hasGoodKnots(const Trajectory& tr) {
  const Eigen::Index last = tr.numKnots() - 1;
  return std::abs(tr.x(last, 0) - kDistance) < 1e-9 && std::abs(tr.x(last, 1) - 1.0) < 1e-9;
}

// h = 0.3 m ends beyond the cycloid's lowest point (phi_f = 4.18 > pi, the bead dips below
// the target and climbs back); h = 1 m ends before it (phi_f = 2.41).
TEST(Brachistochrone, FixedEndPointsTakeTheCycloidTime) {
  for (double h : {0.3, 1.0}) {
    const study::SolveReport o = solveWithDrop(h, h, 21);
    ASSERT_EQ(o.solver.status, SolverStatus::kSolveSucceeded) << h << ": " << o.solver.message;
    const Trajectory& tr = o.trajectory;
    EXPECT_TRUE(hasGoodKnots(tr)) << h;
    EXPECT_NEAR(tr.duration() / cycloidTime(h), 1.0, kTimeTolerance) << h;
    EXPECT_TRUE(o.verified) << h << ": " << o.headline_error;
  }
}

// Halving the step divides the time error by ~16 (fourth order); 12 leaves room for
// Ipopt's 1e-8 tolerance and rules out anything below third order (8).
TEST(Brachistochrone, TimeErrorIsFourthOrder) {
  const double exact = cycloidTime(0.3);
  const study::SolveReport coarse = solveWithDrop(0.3, 0.3, 11), fine = solveWithDrop(0.3, 0.3, 21);
  ASSERT_EQ(coarse.solver.status, SolverStatus::kSolveSucceeded);
  ASSERT_EQ(fine.solver.status, SolverStatus::kSolveSucceeded);
  const double e11 = std::abs(coarse.trajectory.duration() - exact);
  const double e21 = std::abs(fine.trajectory.duration() - exact);
  EXPECT_GT(e11 / e21, 12.0);
  EXPECT_LT(e11 / e21, 20.0);
}

// The drop free in its bounds: the reference minimises the closed-form t(h) by golden
// section, and agrees with transversality's h* = 2 D / pi (an interior optimum). coopt's
// drop error is ~1e-7 m at 21 knots (fourth order, plus Ipopt's tolerance on a flat
// minimum, t'' = 0.4 s/m^2); 1e-6 m allows for it. The bead arrives horizontal.
TEST(Brachistochrone, FreeDropEndsAtTheCycloidsLowestPoint) {
  double a = brachistochrone::kDropLo, b = brachistochrone::kDropHi;
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  for (int i = 0; i < 80; ++i) {
    const double c = b - ratio * (b - a), d = a + ratio * (b - a);
    if (cycloidTime(c) < cycloidTime(d)) b = d; else a = c;
  }
  const double best = 0.5 * (a + b);
  ASSERT_NEAR(best, 2.0 * kDistance / kPi, 1e-6);
  ASSERT_GT(best - brachistochrone::kDropLo, 0.1);
  ASSERT_GT(brachistochrone::kDropHi - best, 0.1);

  const TrajectoryProblem p = brachistochrone::makeProblem();
  const study::SolveReport o = solveWith(p, p.defaults, IpoptOptions{});
  ASSERT_EQ(o.solver.status, SolverStatus::kSolveSucceeded) << o.solver.message;
  const Trajectory& tr = o.trajectory;
  ASSERT_EQ(tr.numKnots(), 21);
  EXPECT_TRUE(hasGoodKnots(tr));
  EXPECT_NEAR(tr.p(0), best, 1e-6);
  EXPECT_NEAR(tr.duration() / cycloidTime(best), 1.0, kTimeTolerance);
  EXPECT_NEAR(tr.u(20, 0), 0.0, 1e-4);  // rad: horizontal at x = D
  EXPECT_TRUE(o.verified) << o.headline_error;
}

TEST(Brachistochrone, GuessDoesNotUseTheAnswer) {
  const TrajectoryProblem p = brachistochrone::makeProblem();
  const Trajectory g = p.initial_guess(21);
  const double mid = 0.5 * (brachistochrone::kDropLo + brachistochrone::kDropHi);
  EXPECT_NEAR(g.p(0), mid, 1e-15);
  EXPECT_NEAR(g.u.maxCoeff() - g.u.minCoeff(), 0.0, 1e-15);  // one straight chute,
  EXPECT_GT(g.duration(), cycloidTime(mid) + 0.01);          // slower than the cycloid
}

}  // namespace
}  // namespace coopt

namespace coopt {
namespace {

// The sensitivity report against closed forms. Time scales as 1 / sqrt(g) (substitute
// v = sqrt(g) v', t = t' / sqrt(g): the collocation equations, equal steps included, keep
// their form, and no state bound is active), so d t* / d g = -t* / (2 g) holds for the
// discrete optimum exactly. The free drop is interior: its reduced gradient is ~0.
TEST(Brachistochrone, SensitivitiesMatchTheTimeScalingAndAnInteriorDrop) {
  const TrajectoryProblem p = brachistochrone::makeProblem();
  IpoptOptions ipopt;
  ipopt.tolerance = 1e-10;
  const study::SolveReport o = solveWith(p, p.defaults, ipopt);
  ASSERT_EQ(o.solver.status, SolverStatus::kSolveSucceeded) << o.solver.message;
  const std::vector<ParameterSensitivity>& s = o.sensitivities;
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].name, "drop");
  EXPECT_EQ(s[0].kind, "interior");
  EXPECT_LT(std::abs(s[0].derivative), 1e-6);  // s/m, against d t/d h ~ 0.3 s/m off the optimum
  EXPECT_EQ(s[1].name, "gravity");
  EXPECT_EQ(s[1].kind, "model constant");
  EXPECT_EQ(s[1].unit, "m/s^2");
  const double tf = o.trajectory.duration();
  EXPECT_NEAR(s[1].derivative, -tf / (2 * kGravity), 1e-6 * tf / kGravity);
}

}  // namespace
}  // namespace coopt
