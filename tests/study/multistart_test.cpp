#include "multistart.h"

#include <set>

#include <gtest/gtest.h>

#include "job_list.h"

namespace coopt {
namespace {

TEST(Multistart, DerivesTheSameSeedsFromTheSameStudySeed) {
  EXPECT_EQ(startSeed(1, 0), startSeed(1, 0));
  std::set<std::uint64_t> seeds;
  for (int i = 0; i < 100; ++i) seeds.insert(startSeed(1, i));
  for (int i = 0; i < 100; ++i) seeds.insert(startSeed(2, i));
  EXPECT_EQ(seeds.size(), 200u);  // no two starts of two studies share one
  for (const std::uint64_t s : seeds) EXPECT_LT(s, std::uint64_t(1) << 53);  // exact in any JSON reader
}

TEST(Multistart, GivesEachStartItsSeedLabelsAndFolder) {
  SolveArgs args;
  args.problem = "cart_pole";
  args.knots = 11;
  args.out = "/tmp/study";
  const std::vector<Job> jobs = multistartJobs(args, 3, 5);
  ASSERT_EQ(jobs.size(), 3u);
  EXPECT_EQ(jobs[2].dir, "/tmp/study/starts/002");
  const std::vector<std::string>& a = jobs[2].args;
  ASSERT_GE(a.size(), 4u);
  EXPECT_EQ(a[0], "solve");
  EXPECT_EQ(a[1], "cart_pole");
  const auto after = [&a](const std::string& flag, int nth = 0) {
    for (size_t i = 0; i + 1 < a.size(); ++i)
      if (a[i] == flag && nth-- == 0) return a[i + 1];
    return std::string("(missing)");
  };
  const std::string seed = std::to_string(startSeed(5, 2));
  EXPECT_EQ(after("--random-guess"), seed);
  EXPECT_EQ(after("--label", 0), "study=multistart");
  EXPECT_EQ(after("--label", 1), "start=2");
  EXPECT_EQ(after("--label", 2), "seed=" + seed);
  EXPECT_EQ(after("--out"), "/tmp/study/starts/002");
  EXPECT_EQ(after("--knots"), "11");
}

TEST(JobList, QuotesWordsTheShellWouldSplitOrExpand) {
  EXPECT_EQ(shellQuote("bat_perch"), "bat_perch");
  EXPECT_EQ(shellQuote("--set=bounds.alpha_m=0.01:0.05"), "--set=bounds.alpha_m=0.01:0.05");
  EXPECT_EQ(shellQuote("a b"), "'a b'");
  EXPECT_EQ(shellQuote("it's"), "'it'\\''s'");
  EXPECT_EQ(shellQuote("$HOME"), "'$HOME'");
  EXPECT_EQ(shellQuote(""), "''");
}

}  // namespace
}  // namespace coopt
