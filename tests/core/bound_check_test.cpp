// The bound checks of a returned point (coopt/bound_check.h): each variable at its nodes,
// and the collocation's polynomials and the re-simulation between them, against problems
// whose answers are known in closed form.
#include "coopt/bound_check.h"

#include <gtest/gtest.h>

#include "core/test_plants.h"
#include "study/solve_with.h"

namespace coopt {
namespace {

// A point outside one bound is named, in the variable's units and relative to its
// typical magnitude; inside every bound, nothing is reported.
TEST(BoundCheck, NamesTheWorstVariableOutsideItsBounds) {
  TrajectoryProblem p = testing::minimumTime(1.0);  // |u| <= 1, mass fixed at 1
  PhaseCollocation nlp(p, CollocationOptions{5});
  Eigen::VectorXd z = nlp.initialPoint();
  Eigen::VectorXd lo(nlp.numVariables()), hi(nlp.numVariables());
  nlp.variableBounds(lo, hi);
  z = z.cwiseMax(lo).cwiseMin(hi);
  EXPECT_FALSE(worstVariableBound(nlp, z.data()).any());

  const int input_at_node_2 = 2 * 3 + 2;  // nodes are [q v u]
  z(input_at_node_2) = 1.0 + 3e-8;
  const BoundViolation v = worstVariableBound(nlp, z.data());
  ASSERT_TRUE(v.any());
  EXPECT_EQ(v.what.substr(0, 15), "force at node 2");
  EXPECT_NEAR(v.amount, 3e-8, 1e-15);
  EXPECT_NEAR(v.relative, 3e-8 / nlp.typicalMagnitudes()(input_at_node_2), 1e-15);
}

// The samples: a collocated state above its bound and a simulated one below, each named
// with its time; the worse of states and inputs is kept for the collocation.
TEST(BoundCheck, SamplesAreCheckedOnBothTrajectories) {
  TrajectoryProblem p = testing::brysonDenham(1.0 / 6.0);
  p.input_bounds.upper(0) = 4.0;
  VerificationReport v;
  v.sample_t = Eigen::Vector3d(0.0, 0.5, 1.0);
  v.sample_x_collocation.setZero(3, 2);
  v.sample_x_collocation(1, 0) = 1.0 / 6.0 + 2e-6;
  v.sample_x = v.sample_x_collocation;
  v.sample_x(1, 0) = 1.0 / 6.0 + 1e-6;
  v.sample_u = Eigen::Vector3d(0.0, 4.0 + 4e-6, 0.0);
  BoundCheck check;
  addSampledBounds(p, Eigen::Vector2d(1.0, 1.0), Eigen::VectorXd::Constant(1, 0.5), v, check);
  EXPECT_EQ(check.collocation.what, "force at t = 0.5 s");  // 8e-6 relative beats q's 2e-6
  EXPECT_NEAR(check.collocation.relative, 8e-6, 1e-12);
  EXPECT_EQ(check.resimulation.what, "q at t = 0.5 s");
  EXPECT_NEAR(check.resimulation.amount, 1e-6, 1e-12);
  EXPECT_FALSE(check.passed(1e-6));
  EXPECT_TRUE(check.passed(1e-5));
}

study::SolveReport solveBrysonDenham(int knots, bool bound_midpoints = false) {
  CollocationOptions options{knots};
  options.transcription = Transcription::kHermiteSimpson;
  options.bound_midpoints = bound_midpoints;
  options.quadrature = CostQuadrature::kCollocation;  // Simpson's rule: exact on u^2 here
  return solveWith(testing::brysonDenham(1.0 / 6.0), options);
}

// Bryson-Denham at an even knot count: no knot at t = 1/2, where q touches its bound, so
// the bound holds at every node while the Hermite cubic between the two middle knots
// crosses it (by 1e-6, 6e-6 of q's typical magnitude 1/6), and the cost lands below the
// true optimum 16/3. Only the check between the nodes can tell: the re-simulation
// replays the same inputs and agrees with the cubic.
TEST(BoundCheck, BrysonDenhamCrossesItsStateBoundBetweenKnots) {
  const study::SolveReport r = solveBrysonDenham(80);
  ASSERT_TRUE(r.solver.converged()) << r.solver.message;
  EXPECT_LT(r.solver.objective, 16.0 / 3.0 - 1e-5);
  EXPECT_FALSE(r.bounds.returned_point.relative > BoundCheck::kVariableTolerance) << r.bounds.returned_point.what;
  EXPECT_EQ(r.bounds.collocation.what, "q at t = 0.5 s");
  EXPECT_GT(r.bounds.collocation.relative, 5e-6);
  EXPECT_GT(r.bounds.resimulation.relative, 5e-6);
  EXPECT_LE(r.headline_error, r.problem.headline_tolerance);  // the re-simulation alone passes
  EXPECT_FALSE(r.verified);
}

// With a knot at t = 1/2 (odd knot count) the optimum's input, piecewise linear with its
// kink there, is the first-order hold's own: J = 16/3 to the solver's tolerance, and the
// bound holds everywhere to its 1e-9 relaxation.
TEST(BoundCheck, BrysonDenhamWithAKnotAtTheTouchPointIsExact) {
  const study::SolveReport r = solveBrysonDenham(81);
  ASSERT_TRUE(r.solver.converged()) << r.solver.message;
  EXPECT_NEAR(r.solver.objective, 16.0 / 3.0, 1e-7);
  EXPECT_LT(r.bounds.collocation.relative, 1e-8);
  EXPECT_TRUE(r.verified);
}

// The same 80 knots with the midpoints bounded too (CollocationOptions::bound_midpoints):
// the middle interval's midpoint is t = 1/2, so the cubic can no longer cross there, and
// the cost comes back to the true optimum from above.
TEST(BoundCheck, BrysonDenhamWithBoundedMidpointsKeepsItsBound) {
  const study::SolveReport r = solveBrysonDenham(80, true);
  ASSERT_TRUE(r.solver.converged()) << r.solver.message;
  EXPECT_GT(r.solver.objective, 16.0 / 3.0 - 1e-7);
  EXPECT_NEAR(r.solver.objective, 16.0 / 3.0, 1e-4);
  EXPECT_LT(r.bounds.collocation.relative, 1e-6) << r.bounds.collocation.what;
  EXPECT_TRUE(r.verified);
}

}  // namespace
}  // namespace coopt
