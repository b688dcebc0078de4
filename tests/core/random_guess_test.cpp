#include "coopt/random_guess.h"

#include <cmath>
#include <limits>
#include <memory>

#include <gtest/gtest.h>

#include "builtin_problems.h"

namespace coopt {
namespace {

TrajectoryProblem bat() { return builtinProblems().find("bat_perch")->make(); }

bool within(const Eigen::MatrixXd& values, const Box& bounds) {
  for (Eigen::Index c = 0; c < values.cols(); ++c)
    for (Eigen::Index k = 0; k < values.rows(); ++k)
      if (values(k, c) < bounds.lower(c) || values(k, c) > bounds.upper(c)) return false;
  return true;
}

TEST(RandomGuess, IsTheSameForTheSameSeedAndDiffersForAnother) {
  const TrajectoryProblem p = bat();
  const Trajectory a = randomGuess(p, 21, 7), b = randomGuess(p, 21, 7), c = randomGuess(p, 21, 8);
  EXPECT_EQ(a.t, b.t);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.p, b.p);
  EXPECT_NE(a.p, c.p);
  EXPECT_NE(a.x, c.x);
}

TEST(RandomGuess, StaysWithinEveryBound) {
  const TrajectoryProblem p = bat();
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const Trajectory g = randomGuess(p, 41, seed);
    ASSERT_EQ(g.numKnots(), 41);
    ASSERT_EQ(g.x.cols(), 12);
    ASSERT_EQ(g.u.cols(), 3);
    EXPECT_TRUE(g.x.allFinite() && g.u.allFinite() && g.p.allFinite());
    EXPECT_TRUE(within(g.x, p.state_bounds)) << "seed " << seed;
    EXPECT_TRUE(within(g.u, p.input_bounds)) << "seed " << seed;
    for (Eigen::Index j = 0; j < g.p.size(); ++j) {
      EXPECT_GE(g.p(j), p.param_bounds.lower(j));
      EXPECT_LE(g.p(j), p.param_bounds.upper(j));
    }
    EXPECT_GE(g.duration(), p.min_duration);
    EXPECT_LE(g.duration(), p.max_duration);
    EXPECT_DOUBLE_EQ(g.t(0), 0.0);
  }
}

TEST(RandomGuess, SpreadsTheDesignOverItsBoundsAndTheDurationAroundTheGuess) {
  const TrajectoryProblem p = bat();
  const double guess_duration = p.initial_guess(21).duration();
  Eigen::VectorXd lowest = p.param_bounds.upper, highest = p.param_bounds.lower;
  double shortest = 1e9, longest = 0.0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const Trajectory g = randomGuess(p, 21, seed);
    lowest = lowest.cwiseMin(g.p);
    highest = highest.cwiseMax(g.p);
    shortest = std::min(shortest, g.duration());
    longest = std::max(longest, g.duration());
  }
  const Eigen::VectorXd width = p.param_bounds.upper - p.param_bounds.lower;
  EXPECT_GT(((highest - lowest).array() / width.array()).minCoeff(), 0.9);  // uniform: nearly all of it
  const RandomGuessOptions defaults;
  EXPECT_LT(shortest, guess_duration / std::pow(defaults.duration_factor, 0.8));
  EXPECT_GT(longest, guess_duration * std::pow(defaults.duration_factor, 0.8));
  EXPECT_GE(shortest, guess_duration / defaults.duration_factor);
  EXPECT_LE(longest, guess_duration * defaults.duration_factor);
}

TEST(RandomGuess, MovesEachStateSmoothlyByAFractionOfItsMagnitude) {
  const TrajectoryProblem p = bat();
  const Trajectory base = p.initial_guess(81), g = randomGuess(p, 81, 3);
  const RandomGuessOptions defaults;
  // q_y: unbounded below, guess -pi..-pi/3, so its typical magnitude is pi.
  const Eigen::VectorXd change = g.x.col(0) - base.x.col(0);
  EXPECT_GT(change.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_LE(change.cwiseAbs().maxCoeff(), defaults.amplitude * M_PI + 1e-12);
  // Smooth: a sum of sines of at most `modes` half-periods changes by at most its
  // amplitude times pi * modes over the whole span, so by 1/80 of that per interval.
  double largest_step = 0.0;
  for (int k = 1; k < 81; ++k) largest_step = std::max(largest_step, std::abs(change(k) - change(k - 1)));
  EXPECT_GT(largest_step, 0.0);
  EXPECT_LE(largest_step, defaults.amplitude * M_PI * M_PI * defaults.modes / 80.0 + 1e-12);
}

TEST(RandomGuess, RefusesTooFewKnotsAndAProblemWithoutAGuess) {
  TrajectoryProblem p = bat();
  EXPECT_THROW(randomGuess(p, 1, 0), std::invalid_argument);
  p.initial_guess = nullptr;
  EXPECT_THROW(randomGuess(p, 21, 0), std::invalid_argument);
}

}  // namespace
}  // namespace coopt
