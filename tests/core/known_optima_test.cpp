// The collocation against answers known in closed form (compare Drake's double-integrator
// tests): a minimum-energy move, a minimum-time move, and both parameter formulations.
#include <cmath>

#include <gtest/gtest.h>

#include "coopt/phase_collocation.h"
#include "coopt/ipopt_solver.h"
#include "core/test_plants.h"

namespace coopt {
namespace {

struct Solved {
  SolverResult result;
  Trajectory trajectory;
};

Solved solve(const TrajectoryProblem& problem, const CollocationOptions& options) {
  PhaseCollocation nlp(problem, options);
  IpoptOptions ipopt;
  ipopt.tolerance = 1e-12;
  Solved s{IpoptSolver(ipopt).solve(nlp), {}};
  if (s.result.z.size() == nlp.numVariables()) s.trajectory = nlp.trajectory(s.result.z.data());
  return s;
}

CollocationOptions knots(int k, CostQuadrature q = CostQuadrature::kTrapezoid) {
  CollocationOptions o;
  o.knots = k;
  o.quadrature = q;
  return o;
}

// Rest to rest over d in time T, minimum of the integral of u^2: u is linear and q cubic,
// J* = 12 d^2 / T^3. Hermite-Simpson holds the cubic exactly and Simpson's rule
// integrates the quadratic u^2 exactly, so the discrete optimum is the continuous one.
TEST(KnownOptima, MinimumEnergyIsExactWithSimpson) {
  const double d = 0.7, T = 1.3;
  for (int k : {3, 6, 11}) {
    const Solved s = solve(testing::minimumEnergy(d, T), knots(k, CostQuadrature::kCollocation));
    ASSERT_EQ(s.result.status, SolverStatus::kSolveSucceeded);
    EXPECT_NEAR(s.result.objective / (12 * d * d / (T * T * T)), 1.0, 1e-8) << k << " knots";
    for (int i = 0; i < k; ++i) {  // u* = 6 d / T^2 (1 - 2 t / T)
      const double t = s.trajectory.t(i);
      EXPECT_NEAR(s.trajectory.u(i, 0), 6 * d / (T * T) * (1 - 2 * t / T), 1e-6);
    }
  }
}

// Every transcription of order 4 or more holds the cubic q and the linear u, and its own
// quadrature integrates u^2 exactly, so the discrete optimum is the continuous one.
TEST(KnownOptima, MinimumEnergyIsExactForEveryHigherOrderTranscription) {
  const double d = 0.7, T = 1.3;
  for (Transcription t : {Transcription::kLobatto3, Transcription::kLobatto4, Transcription::kLobatto5}) {
    CollocationOptions o = knots(4, CostQuadrature::kCollocation);
    o.transcription = t;
    const Solved s = solve(testing::minimumEnergy(d, T), o);
    ASSERT_EQ(s.result.status, SolverStatus::kSolveSucceeded) << toString(t);
    EXPECT_NEAR(s.result.objective / (12 * d * d / (T * T * T)), 1.0, 1e-8) << toString(t);
    for (int n = 0; n < s.trajectory.numKnots(); ++n) {
      const double time = s.trajectory.t(n);
      EXPECT_NEAR(s.trajectory.u(n, 0), 6 * d / (T * T) * (1 - 2 * time / T), 1e-6) << toString(t) << " node " << n;
    }
  }
}

// The trapezoidal transcription is second order in the cost too: J falls fourfold per halving.
TEST(KnownOptima, TrapezoidalTranscriptionIsSecondOrder) {
  const double d = 0.7, T = 1.3, exact = 12 * d * d / (T * T * T);
  double previous = 0.0;
  for (int intervals : {10, 20, 40}) {
    CollocationOptions o = knots(intervals + 1, CostQuadrature::kCollocation);
    o.transcription = Transcription::kTrapezoid;
    const Solved s = solve(testing::minimumEnergy(d, T), o);
    ASSERT_EQ(s.result.status, SolverStatus::kSolveSucceeded);
    const double error = std::abs(s.result.objective - exact);
    if (previous > 0.0) {
      EXPECT_NEAR(std::log2(previous / error), 2.0, 0.1) << intervals;
    }
    previous = error;
  }
}

// The trapezoid is second order: halving the step divides the cost error by about 4.
TEST(KnownOptima, TrapezoidErrorShrinksFourfoldPerHalving) {
  const double d = 0.7, T = 1.3, exact = 12 * d * d / (T * T * T);
  double previous = 0.0;
  for (int intervals : {5, 10, 20, 40}) {
    const Solved s = solve(testing::minimumEnergy(d, T), knots(intervals + 1));
    ASSERT_EQ(s.result.status, SolverStatus::kSolveSucceeded);
    const double error = std::abs(s.result.objective - exact);
    EXPECT_GT(error, 0.0);
    if (previous > 0.0) {
      EXPECT_GT(previous / error, 3.8) << intervals << " intervals";
      EXPECT_LT(previous / error, 4.2) << intervals << " intervals";
    }
    previous = error;
  }
}

// Minimum time with |u| <= 1 from rest to rest: t* = 2 sqrt(d). First-order hold cannot
// switch instantly, so the discrete time is a little longer and converges from above.
TEST(KnownOptima, MinimumTimeApproachesTwoRootD) {
  const double d = 2.0, exact = 2 * std::sqrt(d);
  double previous = 1e9;
  for (int k : {11, 21, 41, 81}) {
    const Solved s = solve(testing::minimumTime(d), knots(k));
    ASSERT_EQ(s.result.status, SolverStatus::kSolveSucceeded) << k;
    const double tf = s.trajectory.duration();
    EXPECT_GE(tf, exact * (1 - 1e-9)) << k;
    EXPECT_LT(tf - exact, previous) << k;
    previous = tf - exact;
  }
  EXPECT_LT(previous / exact, 1e-2);
}

// A design parameter in both formulations: the mass on a rail, free in [1, 3]; the
// lightest is fastest. Shared block and augmented copies must find the same optimum.
TEST(KnownOptima, SharedAndAugmentedAgree) {
  const TrajectoryProblem problem = testing::minimumTime(1.5, 1.0, 3.0);
  CollocationOptions shared = knots(31), augmented = knots(31);
  augmented.formulation = ParamFormulation::kAugmented;
  const Solved a = solve(problem, shared), b = solve(problem, augmented);
  ASSERT_EQ(a.result.status, SolverStatus::kSolveSucceeded);
  ASSERT_EQ(b.result.status, SolverStatus::kSolveSucceeded);
  EXPECT_NEAR(b.trajectory.duration() / a.trajectory.duration(), 1.0, 1e-6);
  EXPECT_NEAR(a.trajectory.p(0), 1.0, 1e-6);
  EXPECT_NEAR(b.trajectory.p(0), 1.0, 1e-6);
}

}  // namespace
}  // namespace coopt
