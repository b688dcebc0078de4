// hopper_jump against its closed form (hopper_jump/hopper_jump.h): the best motor mass and the
// apex height, at the optimum and at fixed motor masses either side of it.
#include "hopper_jump/hopper_jump.h"

#include <gtest/gtest.h>

#include "coopt/study/price_of_sharing.h"
#include "coopt/study/phase_chain.h"
#include "coopt/study/solve.h"
#include "hopper_jump/hopper_jump_plant.h"

namespace coopt {
namespace {

// Ipopt's barrier leaves the force 2e-4 N (1.6e-6 of it) inside its limit u <= c m_a, which
// lowers the apex by 3e-8 m: the closed forms are met to 1e-7 m and 1e-3 N.
constexpr double kApexTolerance = 1e-7, kForceTolerance = 1e-3;

TEST(HopperJump, TheBestMotorAndItsApexAreTheClosedForms) {
  const study::ProgramReport r = study::solve(hopper_jump::makeProblem());
  ASSERT_TRUE(r.good()) << r.solver.message;
  ASSERT_EQ(r.tasks.size(), 2u);
  ASSERT_EQ(r.links.size(), 1u);
  EXPECT_TRUE(r.links[0].passed()) << "lift-off residual " << r.links[0].residual;
  const double best = hopper_jump::bestMotorMass();
  EXPECT_NEAR(r.params(0), best, 1e-5 * best);
  EXPECT_NEAR(-r.solver.objective, hopper_jump::apexHeight(best), kApexTolerance);
  // The push is bang: the force at the motor's limit at every node.
  const Trajectory& push = r.tasks[0].report.trajectory;
  EXPECT_NEAR(push.u.minCoeff(), hopper_jump::kForcePerMass * r.params(0), kForceTolerance);
  // The flight starts with the momentum the impact leaves: v+ = M v- / (M + m_f + m_a).
  const Trajectory& flight = r.tasks[1].report.trajectory;
  const double v_before = push.x(push.numKnots() - 1, 1);
  EXPECT_NEAR(flight.x(0, 1),
              hopper_jump::kBodyMass * v_before / (hopper_jump::kBodyMass + hopper_jump::kFootMass + r.params(0)), 1e-9);
}

// The flight replayed from the push's replayed end through the impact: both phases' motion
// is polynomial, which Hermite-Simpson integrates exactly, so the chain meets the collocation
// to rounding; a flight collocated from a start 0.1 mm off the impact's fails it.
TEST(HopperJump, TheFlightReplayedThroughTheImpactMeetsItsCollocation) {
  const CoDesignProblem problem = hopper_jump::makeProblem();
  const study::ProgramReport r = study::solve(problem);
  ASSERT_TRUE(r.good()) << r.solver.message;
  ASSERT_EQ(r.chain.size(), 1u);
  EXPECT_EQ(r.chain[0].phase, "flight");
  EXPECT_TRUE(r.chain[0].passed());
  EXPECT_LT(r.chain[0].deviation, 1e-12);
  EXPECT_LT(r.chain[0].start_change, 1e-12);

  std::vector<study::TaskReport> off = r.tasks;
  off[1].report.trajectory.x(0, 0) += 1e-4;  // the height the impact keeps
  const std::vector<study::ChainedReplay> chain = study::replayThroughLinks(problem, off, r.params);
  ASSERT_EQ(chain.size(), 1u);
  EXPECT_FALSE(chain[0].passed());
  EXPECT_NEAR(chain[0].start_change, 1e-4, 1e-12);  // the reset puts the height back
  EXPECT_NEAR(chain[0].deviation, 1e-4, 1e-12);     // where the collocation starts
  EXPECT_LT(chain[0].link_residual, 1e-14);
}

// Fixed either side of the best, the motor jumps lower, each as its closed form says.
TEST(HopperJump, AFixedMotorJumpsAsItsClosedFormSays) {
  for (double motor : {0.4, 0.8}) {
    CoDesignProblem fixed = hopper_jump::makeProblem();
    for (Task& phase : fixed.tasks) phase.problem = study::withFixedDesign(phase.problem, Eigen::VectorXd::Constant(1, motor));
    const study::ProgramReport r = study::solve(fixed);
    ASSERT_TRUE(r.good()) << motor << " kg: " << r.solver.message;
    EXPECT_NEAR(-r.solver.objective, hopper_jump::apexHeight(motor), kApexTolerance) << motor << " kg";
    EXPECT_LT(-r.solver.objective, hopper_jump::apexHeight(hopper_jump::bestMotorMass()));
  }
}

}  // namespace
}  // namespace coopt
