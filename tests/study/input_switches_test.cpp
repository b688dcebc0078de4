// Bang-bang switch detection (coopt/study/input_switches.h) on hand-made trajectories of the
// mass rail's plant, whose impulse-equivalent switch times follow by hand.
#include "coopt/study/input_switches.h"

#include <memory>

#include <gtest/gtest.h>

#include "mass_rail/mass_rail.h"

namespace coopt::study {
namespace {

// Ten trapezoid intervals over [0, 1] s with the force at the given knot values.
CollocatedTrajectory railWith(const std::vector<double>& force) {
  const TrajectoryProblem p = mass_rail::makeProblem();
  Trajectory nodes;
  const int k = static_cast<int>(force.size());
  nodes.t = Eigen::VectorXd::LinSpaced(k, 0.0, 1.0);
  nodes.x = Eigen::MatrixXd::Zero(k, 2);
  nodes.u = Eigen::Map<const Eigen::VectorXd>(force.data(), k);
  nodes.p = Eigen::VectorXd::Constant(1, mass_rail::kMassLo);
  return CollocatedTrajectory(p.plant, Transcription::kTrapezoid, nodes);
}

const Box kForce = mass_rail::makeProblem().input_bounds;
const double F = mass_rail::kMaxForce;

TEST(InputSwitches, TheJumpCarriesTheRampsImpulse) {
  // Ramp from +F at 0.4 through F/2 at 0.5 to -F at 0.6: int u = 0.05 F, so the jump with
  // that impulse is at 0.4 + (0.05 F + 0.2 F) / (2 F) = 0.525.
  const std::vector<InputSwitch> s = bangBangSwitches(railWith({F, F, F, F, F, F / 2, -F, -F, -F, -F, -F}), kForce);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].input, 0);
  EXPECT_NEAR(s[0].time, 0.525, 1e-12);
  EXPECT_EQ(s[0].from, F);
  EXPECT_EQ(s[0].to, -F);
  EXPECT_NEAR(s[0].ramp_start, 0.4, 1e-12);
  EXPECT_NEAR(s[0].ramp_end, 0.6, 1e-12);
  // A symmetric ramp switches halfway, and back again.
  const std::vector<InputSwitch> two = bangBangSwitches(railWith({-F, -F, F, F, F, F, F, F, -F, -F, -F}), kForce);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_NEAR(two[0].time, 0.15, 1e-12);
  EXPECT_NEAR(two[1].time, 0.75, 1e-12);
  EXPECT_EQ(two[1].from, F);
}

TEST(InputSwitches, ASlowTransitionOrOneBoundIsNoSwitch) {
  // From +F to -F over five intervals: a smooth transition.
  EXPECT_TRUE(bangBangSwitches(railWith({F, F, F, 0.6 * F, 0.2 * F, 0.0, -0.2 * F, -0.6 * F, -F, -F, -F}), kForce)
                  .empty());
  // Leaves the upper bound and comes back, never reaching the lower one.
  EXPECT_TRUE(bangBangSwitches(railWith({F, F, F, 0.0, F, F, F, F, F, F, F}), kForce).empty());
  // No bounds, or a bound it only approaches to 5 % of the range.
  EXPECT_TRUE(bangBangSwitches(railWith({F, F, F, F, F, -F, -F, -F, -F, -F, -F}), Box{}).empty());
  EXPECT_TRUE(bangBangSwitches(railWith({F, F, F, F, F, -0.9 * F, -0.9 * F, -0.9 * F, -0.9 * F, -0.9 * F,
                                         -0.9 * F}),
                               kForce)
                  .empty());
}

}  // namespace
}  // namespace coopt::study
