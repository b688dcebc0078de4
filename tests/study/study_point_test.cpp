// A study point as a job (the arguments of its `coopt solve`), and the continuation's
// fallback: a failed point is not started from.
#include "study_point.h"

#include <algorithm>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "continuation.h"
#include "builtin_problems.h"

namespace coopt {
namespace {

bool follows(const std::vector<std::string>& args, const std::string& flag, const std::string& value) {
  for (size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == flag && args[i + 1] == value) return true;
  return false;
}

TEST(StudyPoint, IsTheSameSolveAsAJob) {
  SolveArgs study;
  study.problem = "mass_rail";
  study.set = {"knots=11"};
  const StudyPoint point{3, 1.25, {"param.mass=1.25"}, 2};
  const SolveArgs a = pointSolveArgs(study, point, "out/sweep");
  EXPECT_EQ(a.out, "out/sweep/points/003");
  EXPECT_EQ(a.set, (std::vector<std::string>{"knots=11", "param.mass=1.25"}));  // the point's last: it wins
  const std::vector<std::string> args = solveArguments(a);
  EXPECT_EQ(args.front(), "mass_rail");
  EXPECT_TRUE(follows(args, "--set", "param.mass=1.25"));
  EXPECT_TRUE(follows(args, "--init", "out/sweep/points/002/solution.json"));
  EXPECT_EQ(pointSolveArgs(study, StudyPoint{0, 0.5, {}, -1}, "d").init, "");  // from the guess
  EXPECT_EQ(pointDirectory("d", 1234), "d/points/1234");
  EXPECT_EQ(settingText("param.mass", 0.1), "param.mass=0.10000000000000001");  // reads back exactly
}

TEST(Continuation, AFailedPointIsNotStartedFrom) {
  const ProblemRegistry registry = builtinProblems();
  SolveArgs study;
  study.problem = "mass_rail";
  const std::string dir = (std::filesystem::temp_directory_path() / "coopt_continuation_test").string();
  std::filesystem::remove_all(dir);
  // Point 1 asks for t_f <= 0.2 s, which no cart can do (t* >= 1.41 s): infeasible.
  const std::vector<StudyPoint> points{{0, 0.5, {"param.mass=0.5"}, -1},
                                       {1, 1.0, {"param.mass=1", "duration=0.1:0.2"}, 0},
                                       {2, 1.5, {"param.mass=1.5"}, 1}};
  const std::vector<PointResult> r =
      solveInSequence(registry, study, points, dir, nullptr, -1, nullptr, [](const StudyPoint&) { return ""; });
  ASSERT_EQ(r.size(), 3u);
  EXPECT_TRUE(r[0].verified);
  EXPECT_FALSE(r[1].converged);
  EXPECT_EQ(r[1].warm_from, 0);
  EXPECT_TRUE(r[2].verified);
  EXPECT_EQ(r[2].warm_from, 0);  // the last verified point, not the failed one before it
  EXPECT_EQ(studyExitCode(r), 1);
  EXPECT_TRUE(std::filesystem::exists(dir + "/points/002/solution.json"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/points/001/solution.json"));
  EXPECT_NEAR(r[2].objective, 2.0 * std::sqrt(1.5), 0.01);  // t* = 2 sqrt(d m / F_max)
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace coopt
