// Kelly's (2017) cart-pole swing-up, with its pole length fixed and free.
//
// The reference for the fixed design is not published (Kelly plots the solution but gives
// no cost); it was computed independently of the default transcription: the trapezoid
// quadrature (second order, unlike the default Simpson) on 401 and 801 knots, 58.81773 and
// 58.81018, Richardson-extrapolated to 58.80767. A 401-knot Simpson solve gives 58.80767.
#include "cart_pole/cart_pole.h"

#include <cmath>
#include <vector>

#include <boost/numeric/odeint.hpp>
#include <gtest/gtest.h>

#include "cart_pole/cart_pole_plant.h"
#include "study/solve_with.h"

namespace coopt {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kKellyOptimum = 58.80767;  // integral of u^2 [N^2 s] at l = 0.5 m, see above

study::SolveReport solveWithLength(double lo, double hi) {
  TrajectoryProblem p = cart_pole::makeProblem();
  p.param_bounds.lower(0) = lo;
  p.param_bounds.upper(0) = hi;
  return solveWith(p, p.defaults, IpoptOptions{});
}

void expectSolvedAndVerified(const study::SolveReport& o) {
  ASSERT_EQ(o.solver.status, SolverStatus::kSolveSucceeded) << o.solver.message;
  EXPECT_TRUE(o.verified) << "pole deviation " << o.headline_error << " rad";
  const Trajectory& tr = o.trajectory;
  EXPECT_NEAR(tr.duration(), 2.0, 1e-12);
  EXPECT_LT(tr.x.row(0).norm(), 1e-8);
  const Eigen::Vector4d goal(1.0, kPi, 0.0, 0.0);
  EXPECT_LT((tr.x.row(tr.numKnots() - 1).transpose() - goal).norm(), 1e-8);
  EXPECT_LE(tr.u.cwiseAbs().maxCoeff(), 20.0 + 1e-8);
}

TEST(CartPole, FixedKellyDesignMatchesTheFineMeshReference) {
  const study::SolveReport o = solveWithLength(0.5, 0.5);
  expectSolvedAndVerified(o);
  EXPECT_NEAR(o.solver.objective, kKellyOptimum, 1e-3);  // 81 knots: 58.80794
}

// The cost rises with the pole length on this swing pattern (58.81 at 0.5 m, 62.68 at
// 0.55 m): the tip mass must be lifted by 2 l. So the optimum sits on the lower bound,
// 0.45 m, with 55.3052 (fine-mesh reference 55.30487).
TEST(CartPole, FreeLengthLandsOnItsLowerBoundAndLowersTheCost) {
  const study::SolveReport free = solveWithLength(cart_pole::kMinPoleLength, cart_pole::kMaxPoleLength);
  expectSolvedAndVerified(free);
  EXPECT_NEAR(free.trajectory.p(0), cart_pole::kMinPoleLength, 1e-6);
  EXPECT_NEAR(free.solver.objective, 55.30487, 1e-3);
  EXPECT_LT(free.solver.objective, kKellyOptimum - 3.0);
  // Just off the bound the cost is higher (55.99 at 0.46 m): the bound is truly active.
  const study::SolveReport nearby = solveWithLength(0.46, 0.46);
  ASSERT_EQ(nearby.solver.status, SolverStatus::kSolveSucceeded);
  EXPECT_GT(nearby.solver.objective, free.solver.objective + 0.5);
}

// With u = 0 the energy and the horizontal momentum (m1 + m2) q1d + m2 l cos(q2) q2d are
// conserved; Kelly's closed form is checked against the Lagrangian it came from.
TEST(CartPole, UnforcedPlantConservesEnergyAndMomentum) {
  const cart_pole::CartPoleDynamics plant;
  const double l = 0.5, u = 0.0;
  const auto momentum = [&](const std::vector<double>& x) {
    return (plant.m1 + plant.m2) * x[2] + plant.m2 * l * std::cos(x[1]) * x[3];
  };
  std::vector<double> x = {0.0, 2.5, 0.4, -3.0};
  const double e0 = plant.energy(x.data(), l), p0 = momentum(x);
  namespace odeint = boost::numeric::odeint;
  odeint::integrate_adaptive(odeint::make_controlled(1e-12, 1e-12, odeint::runge_kutta_dopri5<std::vector<double>>()),
                             [&](const std::vector<double>& s, std::vector<double>& ds, double) {
                               plant(s.data(), &u, &l, ds.data());
                             },
                             x, 0.0, 10.0, 1e-3);
  EXPECT_NEAR(plant.energy(x.data(), l), e0, 1e-8 * std::abs(e0));
  EXPECT_NEAR(momentum(x), p0, 1e-8);
}

TEST(CartPole, GuessDoesNotUseTheAnswer) {
  const TrajectoryProblem p = cart_pole::makeProblem();
  const Trajectory g = p.initial_guess(p.defaults.knots);
  EXPECT_NEAR(g.p(0), cart_pole::kNominalPoleLength, 1e-15);  // mid-range, not the bound
  EXPECT_EQ(g.u.norm(), 0.0);
  EXPECT_EQ(g.x.rightCols(2).norm(), 0.0);
  EXPECT_NEAR(g.x(g.numKnots() / 2, 1), kPi / 2, 1e-12);  // straight-line angle
}

}  // namespace
}  // namespace coopt
