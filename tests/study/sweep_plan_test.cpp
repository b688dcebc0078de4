// A sweep's points and its table's finite-difference slope, without solving.
#include "coopt/study/sweep_plan.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "mass_rail/mass_rail.h"
#include "coopt/io/settings.h"
#include "coopt/io/study_table.h"

namespace coopt::study {
namespace {

// A point's edits as the text the command line would give them.
std::vector<std::string> texts(const StudyPoint& point) {
  std::vector<std::string> t;
  for (const ProblemEdit& e : point.edits) t.push_back(io::settingText(e));
  return t;
}

std::string refusal(const TrajectoryProblem& p, const SweepSpec& spec) {
  try {
    sweepPoints(p, spec);
    return "";
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
}

TEST(SweepPlan, EachModeMovesOneThing) {
  const TrajectoryProblem p = mass_rail::makeProblem();  // mass in [0.5, 2] kg
  std::vector<StudyPoint> fix = sweepPoints(p, {"mass", 0.5, 2.0, 4, SweepMode::kFix});
  ASSERT_EQ(fix.size(), 4u);
  EXPECT_EQ(texts(fix[1]), (std::vector<std::string>{"param.mass=1"}));
  EXPECT_EQ(fix[3].value, 2.0);
  EXPECT_EQ(fix[0].warm_from, -1);
  EXPECT_EQ(fix[3].warm_from, 2);
  EXPECT_EQ(texts(sweepPoints(p, {"mass", 0.5, 2.0, 4, SweepMode::kUpper})[1]),
            (std::vector<std::string>{"bounds.mass=0.5:1"}));
  EXPECT_EQ(texts(sweepPoints(p, {"mass", 0.5, 2.0, 4, SweepMode::kLower})[1]),
            (std::vector<std::string>{"bounds.mass=1:2"}));
  EXPECT_EQ(sweepPoints(p, {"mass", 1.0, 1.0, 1, SweepMode::kFix}).size(), 1u);
}

TEST(SweepPlan, RefusesBadSweepsNamingWhy) {
  const TrajectoryProblem p = mass_rail::makeProblem();
  EXPECT_NE(refusal(p, {"mas", 0.5, 1.0, 3, SweepMode::kFix}).find("it has: mass"), std::string::npos);
  EXPECT_NE(refusal(p, {"mass", 1.0, 1.0, 3, SweepMode::kFix}).find("--from equals --to"), std::string::npos);
  EXPECT_NE(refusal(p, {"mass", 0.5, 1.0, 0, SweepMode::kFix}).find("--steps 0"), std::string::npos);
  EXPECT_NE(refusal(p, {"mass", 0.5, 2.5, 3, SweepMode::kFix}).find("2.5 lies outside its bounds"), std::string::npos);
  EXPECT_NE(refusal(p, {"mass", 0.4, 1.0, 3, SweepMode::kUpper}).find("0.4"), std::string::npos);
}

TEST(SweepPlan, KnowsWhenEachPointIsLooser) {
  EXPECT_TRUE(eachPointLooser({"mass", 0.5, 2.0, 4, SweepMode::kUpper}));   // upper bound rising
  EXPECT_FALSE(eachPointLooser({"mass", 2.0, 0.5, 4, SweepMode::kUpper}));
  EXPECT_TRUE(eachPointLooser({"mass", 2.0, 0.5, 4, SweepMode::kLower}));   // lower bound falling
  EXPECT_FALSE(eachPointLooser({"mass", 0.5, 2.0, 4, SweepMode::kLower}));
  EXPECT_FALSE(eachPointLooser({"mass", 0.5, 2.0, 4, SweepMode::kFix}));    // no order between fixed values
}

TEST(SweepPlan, ReadsTheSweptParametersSensitivity) {
  const std::vector<ParameterSensitivity> at_upper{{"mass", "upper bound", 2.0, -0.7, "kg"},
                                                   {"gravity", "model constant", 9.81, 0.1, "m/s^2"}};
  const std::vector<ParameterSensitivity> fixed{{"mass", "fixed", 1.0, 1.0, "kg"}};
  const std::vector<ParameterSensitivity> interior{{"mass", "interior", 1.0, 1e-9, "kg"}};
  EXPECT_EQ(sweptSensitivity({"mass", 0.5, 2.0, 4, SweepMode::kFix}, fixed), 1.0);
  EXPECT_EQ(sweptSensitivity({"mass", 0.5, 2.0, 4, SweepMode::kUpper}, at_upper), -0.7);
  EXPECT_EQ(sweptSensitivity({"mass", 0.5, 2.0, 4, SweepMode::kLower}, at_upper), 0.0);  // the lower bound is free
  EXPECT_EQ(sweptSensitivity({"mass", 0.5, 2.0, 4, SweepMode::kUpper}, interior), 0.0);
  EXPECT_EQ(sweptSensitivity({"mass", 0.5, 0.5, 1, SweepMode::kLower}, fixed), 1.0);
  EXPECT_TRUE(std::isnan(sweptSensitivity({"mass", 0.5, 2.0, 4, SweepMode::kFix}, {})));  // no report
  EXPECT_TRUE(std::isnan(sweptSensitivity({"gravity", 0.5, 2.0, 4, SweepMode::kFix}, at_upper)));
}

PointResult point(double value, double objective, bool verified = true) {
  PointResult r;
  r.value = value;
  r.run.solver.status = SolverStatus::kSolveSucceeded;
  r.run.solver.objective = objective;
  r.run.verified = verified;
  return r;
}

TEST(StudyTable, SlopesOfTheObjectiveCurve) {
  // J = v^2 at 1, 2, 3, 4, 5 with 4 failed: central where both neighbours are verified,
  // one-sided at the ends of a verified run, none at the failed point.
  const std::vector<double> s =
      io::objectiveSlopes({point(1, 1), point(2, 4), point(3, 9), point(4, 0, false), point(5, 25)});
  EXPECT_DOUBLE_EQ(s[0], 3.0);
  EXPECT_DOUBLE_EQ(s[1], 4.0);
  EXPECT_DOUBLE_EQ(s[2], 5.0);
  EXPECT_TRUE(std::isnan(s[3]));
  EXPECT_TRUE(std::isnan(s[4]));  // alone: no neighbour to difference with
}

}  // namespace
}  // namespace coopt::study
