#include "coopt/typical_magnitude.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace coopt {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(TypicalMagnitude, IsTheLargestFiniteBoundOrGuess) {
  EXPECT_DOUBLE_EQ(typicalMagnitude(-0.04, 0.03, 0.01), 0.04);    // a shifter in metres
  EXPECT_DOUBLE_EQ(typicalMagnitude(-kInf, 0.314, 3.14), 3.14);   // pitch: the guess is larger
  EXPECT_DOUBLE_EQ(typicalMagnitude(0.01, 0.03, 0.02), 0.03);     // a mass in kilograms
  EXPECT_DOUBLE_EQ(typicalMagnitude(-kInf, kInf, -7.0), 7.0);     // only the guess says anything
}

TEST(TypicalMagnitude, IsOneWhenNothingIsKnownAndNeverZero) {
  EXPECT_DOUBLE_EQ(typicalMagnitude(-kInf, kInf, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(typicalMagnitude(0.0, 0.0, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(typicalMagnitude(-kInf, kInf, std::nan("")), 1.0);
  // 1e20 is the problems' "no bound" (TrajectoryProblem::max_duration), not a magnitude.
  EXPECT_DOUBLE_EQ(typicalMagnitude(0.0, 1e20, 0.25), 0.25);
  EXPECT_DOUBLE_EQ(typicalMagnitude(-1e20, 1e20, 0.0), 1.0);
}

}  // namespace
}  // namespace coopt
