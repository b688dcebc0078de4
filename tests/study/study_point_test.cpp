// A study point's edits, and the continuation's rule: a point that did not converge is not
// started from; one that converged is, verified or not, with its multipliers.
#include "coopt/study/study_point.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "coopt/study/continuation.h"
#include "mass_rail/mass_rail.h"

namespace coopt::study {
namespace {

TEST(StudyPoint, AppliesItsEditsAfterTheStudysOwn) {
  SolveSetup study{mass_rail::makeProblem(), {}};
  apply({edit::Knots{11}, edit::FixParameter{"mass", 0.7}}, study);
  const StudyPoint point{3, 1.25, {edit::FixParameter{"mass", 1.25}}, 2};
  const WarmPoint warm{study.problem.initial_guess(11), std::nullopt};
  const SolveSetup s = pointSetup(study, point, &warm);
  EXPECT_EQ(collocationOf(s.problem, s.options).knots, 11);  // the study's edit stays
  EXPECT_EQ(s.problem.param_bounds.lower(0), 1.25);           // the point's wins
  EXPECT_EQ(s.problem.param_bounds.upper(0), 1.25);
  ASSERT_TRUE(s.options.warm_start);
  EXPECT_EQ(s.options.warm_start_kind, WarmStartKind::kNearbyOptimum);
  EXPECT_FALSE(pointSetup(study, StudyPoint{0, 0.5, {}, -1}, nullptr).options.warm_start);
  EXPECT_THROW(pointSetup(study, StudyPoint{1, 0.5, {edit::FixParameter{"volume", 1.0}}, -1}, nullptr),
               std::invalid_argument);
  EXPECT_THROW(checkPoints(study, {StudyPoint{4, 0.5, {edit::Bounds{"mass", 2.0, 1.0}}, -1}}), std::invalid_argument);
}

// Records what the continuation tells its observer.
struct Recorder : ContinuationObserver {
  std::vector<int> solved_points, refused_points, with_multipliers;
  void solved(const StudyPoint& p, const SolveReport& report, PointResult& result) override {
    solved_points.push_back(p.index);
    if (report.start.with_multipliers) with_multipliers.push_back(p.index);
    EXPECT_EQ(report.hasIterate(), !std::isnan(result.run.final_time));
  }
  void refused(const StudyPoint& p, const std::string&, PointResult&) override { refused_points.push_back(p.index); }
};

TEST(Continuation, AFailedPointIsNotStartedFrom) {
  const SolveSetup study{mass_rail::makeProblem(), {}};
  // Point 1 asks for t_f <= 0.2 s, which no cart can do (t* >= 1.41 s): infeasible.
  const std::vector<StudyPoint> points{{0, 0.5, {edit::FixParameter{"mass", 0.5}}, -1},
                                       {1, 1.0, {edit::FixParameter{"mass", 1.0}, edit::Duration{0.1, 0.2}}, 0},
                                       {2, 1.5, {edit::FixParameter{"mass", 1.5}}, 1}};
  Recorder recorder;
  const std::vector<PointResult> r = solveInSequence(study, points, nullptr, -1, recorder);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(recorder.solved_points, (std::vector<int>{0, 1, 2}));
  EXPECT_TRUE(recorder.refused_points.empty());
  EXPECT_TRUE(r[0].verified());
  EXPECT_FALSE(r[1].converged());
  EXPECT_EQ(r[1].warm_from, 0);
  EXPECT_TRUE(r[2].verified());
  EXPECT_EQ(r[2].warm_from, 0);  // the last converged point, not the failed one before it
  EXPECT_EQ(recorder.with_multipliers, (std::vector<int>{1, 2}));
  EXPECT_EQ(studyExitCode(r), 1);
  EXPECT_NEAR(r[2].run.solver.objective, 2.0 * std::sqrt(1.5), 0.01);  // t* = 2 sqrt(d m / F_max)
}

// A tolerance on the re-simulation no solve can meet: every point converges and none is
// verified (as the bat's sweep of alpha_m crosses a bound between its knots). Each point
// still starts from its converged neighbour, with its multipliers, and reaches the optimum
// the closed form gives.
TEST(Continuation, AConvergedButUnverifiedPointIsStartedFrom) {
  SolveSetup study{mass_rail::makeProblem(), {}};
  study.problem.headline_tolerance = 1e-300;
  const std::vector<StudyPoint> points{{0, 0.5, {edit::FixParameter{"mass", 0.5}}, -1},
                                       {1, 1.0, {edit::FixParameter{"mass", 1.0}}, 0},
                                       {2, 1.5, {edit::FixParameter{"mass", 1.5}}, 1}};
  Recorder recorder;
  const std::vector<PointResult> r = solveInSequence(study, points, nullptr, -1, recorder);
  ASSERT_EQ(r.size(), 3u);
  for (const PointResult& p : r) {
    EXPECT_TRUE(p.converged()) << p.index;
    EXPECT_FALSE(p.verified()) << p.index;
    EXPECT_NEAR(p.run.solver.objective, 2.0 * std::sqrt(p.value), 0.01) << p.index;  // t* = 2 sqrt(d m / F_max)
  }
  EXPECT_EQ(r[0].warm_from, -1);
  EXPECT_EQ(r[1].warm_from, 0);
  EXPECT_EQ(r[2].warm_from, 1);
  EXPECT_EQ(recorder.with_multipliers, (std::vector<int>{1, 2}));
  EXPECT_EQ(studyExitCode(r), 3);
}

}  // namespace
}  // namespace coopt::study
