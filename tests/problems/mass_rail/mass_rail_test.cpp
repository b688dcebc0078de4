// The mass on a rail end to end against the bang-bang answer: m* = m_lo and
// t* = 2 sqrt(d m_lo / F_max) = sqrt(2) s (mass_rail/mass_rail.h).
#include "mass_rail/mass_rail.h"

#include <cmath>

#include <gtest/gtest.h>

#include "study/solve_with.h"

namespace coopt {
namespace {

const double kExact = 2.0 * std::sqrt(mass_rail::kDistance * mass_rail::kMassLo / mass_rail::kMaxForce);

study::SolveReport solveRail(int knots) {
  CollocationOptions options = mass_rail::makeProblem().defaults;
  options.knots = knots;
  return solveWith(mass_rail::makeProblem(), options, IpoptOptions{});
}

// First-order hold cannot switch the force at once: it ramps from +F_max to -F_max over
// whole intervals. A symmetric ramp of width w covers d = (F_max / m)(T^2 / 4 - w^2 / 12),
// so T = t* / sqrt(1 - w^2 / (3 T^2)). With N (even) intervals the ramp spans the two
// around the middle knot, w = 2 T / N: T / t* = 1 / sqrt(1 - 4 / (3 N^2)), 1.67e-3 above
// t* at the default 21 knots. Ipopt's 1e-8 tolerance leaves ~1e-8 on top.
double rampTime(int knots) {
  const double n = knots - 1;
  return kExact / std::sqrt(1.0 - 4.0 / (3.0 * n * n));
}

TEST(MassRail, DefaultSolveIsTheLightestCartNearTheBangBangTime) {
  const study::SolveReport o = solveRail(mass_rail::makeProblem().defaults.knots);
  ASSERT_EQ(o.solver.status, SolverStatus::kSolveSucceeded) << o.solver.message;
  const Trajectory& tr = o.trajectory;
  ASSERT_EQ(tr.numKnots(), 21);
  EXPECT_NEAR(tr.p(0), mass_rail::kMassLo, 1e-6);
  EXPECT_GT(tr.duration(), kExact);                      // converges from above
  EXPECT_LT(tr.duration() / kExact - 1.0, 2e-3);         // the ramp bound 4 / (6 N^2) = 1.7e-3
  EXPECT_NEAR(tr.duration(), rampTime(21), 1e-6 * kExact);  // and the ramp itself
  EXPECT_TRUE(o.verified) << o.headline_error;
}

// Doubling the intervals quarters the ramp's excess time (it is second order in h).
TEST(MassRail, ErrorShrinksFourfoldFrom21To41Knots) {
  const study::SolveReport coarse = solveRail(21), fine = solveRail(41);
  ASSERT_EQ(coarse.solver.status, SolverStatus::kSolveSucceeded);
  ASSERT_EQ(fine.solver.status, SolverStatus::kSolveSucceeded);
  const double e21 = coarse.trajectory.duration() - kExact;
  const double e41 = fine.trajectory.duration() - kExact;
  EXPECT_GT(e41, 0.0);
  EXPECT_LT(e41, e21);
  EXPECT_NEAR(e21 / e41, (rampTime(21) - kExact) / (rampTime(41) - kExact), 0.05);  // ~4.0
  EXPECT_NEAR(fine.trajectory.p(0), mass_rail::kMassLo, 1e-6);
}

// lgl4 interpolates the input by the cubic through each interval's four nodes, so where
// the force switches from +F_max to -F_max the cubic overshoots |F| <= F_max between the
// nodes (by 12 % of F_max at 81 knots), every node within its bounds. The bound check
// between the nodes fails it on its own; the re-simulation replays that same cubic and
// cannot see a crossed bound.
TEST(MassRail, Lgl4InputOvershootsItsBoundBetweenNodesAndFailsTheVerification) {
  const TrajectoryProblem p = mass_rail::makeProblem();
  CollocationOptions options = p.defaults;
  options.knots = 81;
  options.transcription = Transcription::kLobatto4;
  const study::SolveReport o = solveWith(p, options, IpoptOptions{});
  ASSERT_EQ(o.solver.status, SolverStatus::kSolveSucceeded) << o.solver.message;
  EXPECT_LE(o.bounds.returned_point.relative, BoundCheck::kVariableTolerance) << o.bounds.returned_point.what;
  EXPECT_EQ(o.bounds.collocation.what.substr(0, 10), "force at t");
  EXPECT_GT(o.bounds.collocation.amount, 0.1 * mass_rail::kMaxForce);
  EXPECT_FALSE(o.bounds.resimulation.any());
  EXPECT_FALSE(o.bounds.passed(p.bound_tolerance));
  EXPECT_FALSE(o.verified);
}

TEST(MassRail, GuessDoesNotUseTheAnswer) {
  const TrajectoryProblem p = mass_rail::makeProblem();
  const Trajectory g = p.initial_guess(21);
  EXPECT_NEAR(g.p(0), 0.5 * (mass_rail::kMassLo + mass_rail::kMassHi), 1e-15);
  EXPECT_EQ(g.u.norm(), 0.0);
  EXPECT_GT(std::abs(g.duration() - kExact), 0.1);
}

}  // namespace
}  // namespace coopt

namespace coopt {
namespace {

// t* = 2 sqrt(d m / F) with m at its lower bound, so the bound is worth d t*/d m = t* / (2 m):
// the bound multiplier the sensitivity report gives, against the closed form.
TEST(MassRail, LowerMassBoundIsWorthHalfTheTimePerMass) {
  const TrajectoryProblem p = mass_rail::makeProblem();
  const study::SolveReport o = solveWith(p, p.defaults, IpoptOptions{});
  ASSERT_EQ(o.solver.status, SolverStatus::kSolveSucceeded) << o.solver.message;
  ASSERT_EQ(o.sensitivities.size(), 1u);
  const ParameterSensitivity& s = o.sensitivities[0];
  EXPECT_EQ(s.kind, "lower bound");
  EXPECT_NEAR(s.derivative, kExact / (2 * mass_rail::kMassLo), 1e-3 * kExact / mass_rail::kMassLo);
}

// A mesh with two short intervals, 1 % of t_f each, around the switch at t*/2 (and 0.1 t_f
// elsewhere): the ramp shrinks to w = 0.02 T, and T / t* = 1 / sqrt(1 - w^2 / (3 T^2)) =
// 1 + 6.7e-5, where the uniform mesh of as many knots is 1 + 4.7e-3 above t*.
TEST(MassRail, AMeshRefinedAtTheSwitchShrinksItsRampAsTheClosedFormSays) {
  CollocationOptions options = mass_rail::makeProblem().defaults;
  options.knots = 0;
  options.mesh = {0.0, 0.1, 0.2, 0.3, 0.4, 0.49, 0.5, 0.51, 0.6, 0.7, 0.8, 0.9, 1.0};
  const study::SolveReport o = solveWith(mass_rail::makeProblem(), options, IpoptOptions{});
  ASSERT_EQ(o.solver.status, SolverStatus::kSolveSucceeded) << o.solver.message;
  EXPECT_TRUE(o.verified);
  const double w = 0.02;
  EXPECT_NEAR(o.trajectory.duration(), kExact / std::sqrt(1.0 - w * w / 3.0), 1e-6 * kExact);
  EXPECT_GT(solveRail(13).trajectory.duration() / kExact - 1.0, 4e-3);
}

}  // namespace
}  // namespace coopt
