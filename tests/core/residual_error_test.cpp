#include "coopt/residual_error.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "core/exact_trajectories.h"

namespace coopt {
namespace {

using testing::exactCubic;
using testing::railPlant;

TEST(ResidualError, VanishesOnAnExactTrajectory) {
  for (Transcription t : {Transcription::kHermiteSimpson, Transcription::kLobatto3, Transcription::kLobatto4}) {
    const ResidualErrors e = integratedResidual(CollocatedTrajectory(railPlant(), t, exactCubic(t, 5, 2.0)));
    ASSERT_EQ(e.per_interval.size(), 5u) << toString(t);
    EXPECT_LT(e.max, 1e-13) << toString(t);
  }
}

// A force off by 10% on one knot puts the residual on the intervals that touch it and
// nowhere else, and the sum is the sum of the parts.
TEST(ResidualError, LocatesAWrongInput) {
  Trajectory tr = exactCubic(Transcription::kHermiteSimpson, 6, 2.0);
  tr.u(3, 0) *= 1.1;
  const ResidualErrors e = integratedResidual(CollocatedTrajectory(railPlant(), Transcription::kHermiteSimpson, tr));
  double sum = 0.0;
  for (int i = 0; i < 6; ++i) {
    sum += e.per_interval[i];
    if (i == 2 || i == 3) EXPECT_GT(e.per_interval[i], 1e-4) << i;
    else EXPECT_LT(e.per_interval[i], 1e-13) << i;
  }
  EXPECT_NEAR(e.sum, sum, 1e-15);
  EXPECT_DOUBLE_EQ(e.max, std::max(e.per_interval[2], e.per_interval[3]));
}

// For the trapezoid, q' = v is integrated by the trapezoidal rule: with a cubic q the
// residual is the rule's error, which falls like h^3 per interval (h^2 summed).
TEST(ResidualError, FallsWithTheTrapezoidsOrder) {
  const auto sumFor = [](int intervals) {
    return integratedResidual(CollocatedTrajectory(railPlant(), Transcription::kTrapezoid,
                                                   exactCubic(Transcription::kTrapezoid, intervals, 2.0)))
        .sum;
  };
  // The knot values are exact but the trapezoid's quadratic is not the cubic: its slope
  // misses v, so the residual is nonzero and falls as h^2 summed over intervals.
  const double coarse = sumFor(10), fine = sumFor(20);
  ASSERT_GT(coarse, 0.0);
  EXPECT_NEAR(std::log2(coarse / fine), 2.0, 0.1);
}

}  // namespace
}  // namespace coopt
