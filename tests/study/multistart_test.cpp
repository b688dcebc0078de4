// Multi-start: seeds, the in-process executor on a problem with one optimum, and the job
// list's quoting.
#include "coopt/study/multistart.h"

#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "coopt/io/job_list.h"
#include "mass_rail/mass_rail.h"

namespace coopt::study {
namespace {

TEST(Multistart, DerivesTheSameSeedsFromTheSameStudySeed) {
  EXPECT_EQ(startSeed(1, 0), startSeed(1, 0));
  std::set<std::uint64_t> seeds;
  for (int i = 0; i < 100; ++i) seeds.insert(startSeed(1, i));
  for (int i = 0; i < 100; ++i) seeds.insert(startSeed(2, i));
  EXPECT_EQ(seeds.size(), 200u);  // no two starts of two studies share one
  for (const std::uint64_t s : seeds) EXPECT_LT(s, std::uint64_t(1) << 53);  // exact in any JSON reader
  const std::vector<StartPlan> plans = startPlans({3, 5, {}});
  ASSERT_EQ(plans.size(), 3u);
  EXPECT_EQ(plans[2].index, 2);
  EXPECT_EQ(plans[2].seed, startSeed(5, 2));
  EXPECT_THROW(startPlans({0, 5, {}}), std::invalid_argument);
}

// The mass on a rail has one optimum (t* = 2 sqrt(d m_lo / F_max) at the lightest cart, in
// the continuous problem): every start, whatever its random guess, must find the optimum the
// solve from the problem's own guess finds, and they form one cluster.
TEST(Multistart, InProcessStartsOfAProblemWithOneOptimumAgree) {
  SolveSetup setup{mass_rail::makeProblem(), {}};
  setup.options.ipopt.max_iterations = kMultistartMaxIter;
  InProcessExecutor here(setup);
  int reported = 0;
  const MultistartResult m = multistart({4, 7, {}}, here, [&](const StartResult&) { ++reported; });
  EXPECT_EQ(reported, 4);
  ASSERT_EQ(m.starts.size(), 4u);
  ASSERT_EQ(m.optima.size(), 1u);
  EXPECT_EQ(m.optima[0].members.size(), 4u);
  ASSERT_GE(m.best, 0);
  ASSERT_TRUE(m.starts[m.best].report);
  EXPECT_TRUE(m.starts[m.best].report->good());
  const SolveReport from_guess = solve(setup);
  ASSERT_TRUE(from_guess.good());
  EXPECT_NEAR(m.optima[0].objective, from_guess.solver.objective, 1e-7);
  EXPECT_NEAR(m.optima[0].objective, setup.problem.reference.value, 5e-3);  // the mesh's error, order h^2
  for (const StartResult& s : m.starts) ASSERT_TRUE(s.run) << s.error;
  // Different seeds give different guesses: the starts took different paths.
  std::set<int> iterations;
  for (const StartResult& s : m.starts) iterations.insert(s.run->solver.iterations);
  EXPECT_GT(iterations.size(), 1u);
}

TEST(JobList, QuotesWordsTheShellWouldSplitOrExpand) {
  EXPECT_EQ(io::shellQuote("bat_perch"), "bat_perch");
  EXPECT_EQ(io::shellQuote("--set=bounds.alpha_m=0.01:0.05"), "--set=bounds.alpha_m=0.01:0.05");
  EXPECT_EQ(io::shellQuote("a b"), "'a b'");
  EXPECT_EQ(io::shellQuote("it's"), "'it'\\''s'");
  EXPECT_EQ(io::shellQuote("$HOME"), "'$HOME'");
  EXPECT_EQ(io::shellQuote(""), "''");
}

}  // namespace
}  // namespace coopt::study
