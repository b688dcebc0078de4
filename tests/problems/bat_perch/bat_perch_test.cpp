// The bat perch end to end: the figures of thesis section 4.3 (t_f = 266 ms,
// alpha = (10, 10, 30) g, re-simulated pitch within ~1e-5 rad).
#include "bat_perch/bat_perch.h"

#include <cmath>

#include <gtest/gtest.h>

#include "coopt/study/mesh_refinement.h"
#include "study/solve_with.h"

namespace coopt {
namespace {

constexpr double kPi = 3.14159265358979323846;

study::SolveReport solveBat(ParamFormulation formulation, double tolerance = IpoptOptions{}.tolerance) {
  const TrajectoryProblem problem = bat_perch::makeProblem();
  CollocationOptions options = problem.defaults;  // 81 knots, equal steps, trapezoid
  options.formulation = formulation;
  IpoptOptions ipopt;
  ipopt.tolerance = tolerance;
  return solveWith(problem, options, ipopt);
}

void expectThesisOptimum(const study::SolveReport& o) {
  ASSERT_EQ(o.solver.status, SolverStatus::kSolveSucceeded) << o.solver.message;
  const Trajectory& tr = o.trajectory;
  ASSERT_EQ(tr.numKnots(), 81);
  EXPECT_NEAR(tr.duration(), 0.266, 0.01 * 0.266);
  const Eigen::Vector3d grams = tr.p * 1e3;
  EXPECT_NEAR(grams(0), 10.0, 0.01);
  EXPECT_NEAR(grams(1), 10.0, 0.01);
  EXPECT_NEAR(grams(2), 30.0, 0.01);
  // (4.9) at both ends.
  EXPECT_NEAR(tr.x(0, 0), -kPi / 3, 1e-6);
  EXPECT_NEAR(tr.x(0, 6), 0.0, 1e-6);
  const Eigen::VectorXd xf = tr.x.row(80);
  EXPECT_NEAR(xf(0), -kPi, 1e-6);
  for (int i : {1, 2, 7, 8}) EXPECT_NEAR(xf(i), 0.0, 1e-6) << o.problem.state_names[i];
  // The point returned is the one Ipopt converged to: its defects are at the tolerance,
  // not the 5e-3 rad/s^2 that moving the bang-bang inputs onto their bounds leaves.
  EXPECT_LT(o.max_defect, 1e-6);
  // The optimal inputs, replayed, track the collocation pitch (thesis fig. 4.5).
  EXPECT_TRUE(o.verification.finite);
  EXPECT_LT(o.headline_error, 1e-4);
  EXPECT_TRUE(o.verified);
}

TEST(BatPerch, SharedFormulationReachesTheThesisOptimum) {
  const study::SolveReport o = solveBat(ParamFormulation::kShared);
  expectThesisOptimum(o);
  EXPECT_NEAR(o.trajectory.duration(), 0.2658, 0.0005);
  // The thesis' 266 ms is rounded to the millisecond: the problem says so, and the error
  // against it lies within that rounding.
  EXPECT_EQ(o.problem.reference.kind, ReferenceKind::kPublished);
  EXPECT_LE(std::abs(study::referenceError(o)), o.problem.reference.uncertainty);
  EXPECT_NEAR(study::referenceError(o), o.solver.objective - 0.266, 1e-15);
}

// With L-BFGS the augmented form is reported to stall in a worse local minimum; here it
// converges to the shared optimum, so both are held to the same figures. At the default
// tol 1e-8 each stops up to 0.1 mg inside its mass bounds (the bounds' multipliers are
// small in seconds per kilogram), 2e-6 apart in t_f; at 1e-10 they agree to 1e-8.
TEST(BatPerch, AugmentedFormulationAgreesWithShared) {
  const study::SolveReport shared = solveBat(ParamFormulation::kShared, 1e-10);
  const study::SolveReport augmented = solveBat(ParamFormulation::kAugmented, 1e-10);
  expectThesisOptimum(augmented);
  EXPECT_NEAR(augmented.trajectory.duration() / shared.trajectory.duration(), 1.0, 1e-6);
  EXPECT_LT(augmented.param_spread.maxCoeff(), 1e-9);  // kg: the copies agree
}

// Issue 19's target: a re-simulated pitch within 1e-7 rad on at most 200 intervals, where a
// uniform mesh needs about 280 (docs/accuracy.md). The residual estimate is relative to each
// state's range, the pitch's about pi, and the pitch error comes out near 0.15 TOL: TOL =
// 5e-7. The passes stay on the default solve's branch (not the 276.6 ms optimum a cold
// barrier parameter finds) and its t_f, which the refined mesh lowers by 5e-5 at most.
TEST(BatPerch, RefinementReachesAPitchErrorOf1e7OnFewerThan200Intervals) {
  const TrajectoryProblem problem = bat_perch::makeProblem();
  study::SolveSetup setup{problem, {}};
  study::RefinementOptions r;
  r.tolerance = 5e-7;
  const study::SolveReport s = study::refineMesh(setup, r);
  ASSERT_TRUE(s.good()) << s.solver.message;
  EXPECT_TRUE(study::meetsTolerance(s, r.tolerance));
  EXPECT_LE(s.headline_error, 1e-7);
  EXPECT_LE(s.options.knots - 1, 200);
  const study::SolveReport uniform = solveWith(problem, problem.defaults);
  EXPECT_NEAR(s.solver.objective / uniform.solver.objective, 1.0, 5e-5);
  for (const study::RefinementPass& p : s.refinement) EXPECT_FALSE(p.restarted);
}

TEST(BatPerch, GuessDoesNotUseTheAnswer) {
  const TrajectoryProblem p = bat_perch::makeProblem();
  const Trajectory g = p.initial_guess(81);
  EXPECT_NEAR(g.duration(), 0.3, 1e-12);
  EXPECT_NEAR((g.p - 0.5 * (p.param_bounds.lower + p.param_bounds.upper)).norm(), 0.0, 1e-15);
  EXPECT_EQ(g.u.norm(), 0.0);
}

}  // namespace
}  // namespace coopt
