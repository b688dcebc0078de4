#include "builtin_problems.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace coopt {
namespace {

TEST(ProblemRegistry, BuiltinsAreDiscoveredFromTheProblemsFolder) {
  const ProblemEntry* bat = builtinProblems().find("bat_perch");
  ASSERT_NE(bat, nullptr);
  EXPECT_FALSE(bat->summary.empty());
  const TrajectoryProblem p = bat->make();
  EXPECT_EQ(p.name, "bat_perch");
  EXPECT_NO_THROW(validate(p));
  EXPECT_EQ(builtinProblems().find("no_such_problem"), nullptr);
}

TEST(ProblemRegistry, RefusesDuplicatesAndBlanks) {
  ProblemRegistry r;
  const auto make = [] { return TrajectoryProblem{}; };
  r.add({"a", "first", make});
  EXPECT_THROW(r.add({"a", "again", make}), std::invalid_argument);
  EXPECT_THROW(r.add({"", "blank", make}), std::invalid_argument);
  EXPECT_THROW(r.add({"b", "no factory", nullptr}), std::invalid_argument);
  EXPECT_EQ(r.entries().size(), 1u);
}

}  // namespace
}  // namespace coopt
