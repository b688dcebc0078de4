#include "coopt/study/optimum_clusters.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace coopt::study {
namespace {

// A run of a two-parameter problem with bounds [0, 1] and [0, 10].
// exit_code as the command line's: 0 solved and verified, 3 solved but not verified, 1 failed.
RunSummary run(double objective, double p0, double p1, int exit_code = 0) {
  RunSummary r;
  r.solver.objective = objective;
  r.solver.status = exit_code == 1 ? SolverStatus::kInfeasibleProblemDetected : SolverStatus::kSolveSucceeded;
  r.verified = exit_code == 0;
  r.params = Eigen::Vector2d(p0, p1);
  r.problem.param_bounds.lower = Eigen::Vector2d(0.0, 0.0);
  r.problem.param_bounds.upper = Eigen::Vector2d(1.0, 10.0);
  return r;
}

TEST(OptimumClusters, GroupsRunsThatAgreeInObjectiveAndDesign) {
  const std::vector<RunSummary> runs = {run(0.3027, 0.2, 5.0), run(0.2658, 0.0, 10.0), run(0.26580001, 0.0, 10.0),
                                        run(0.2766, 0.5, 1.0), run(0.3027000002, 0.2, 5.0), run(0.2658, 0.0, 10.0, 3)};
  const std::vector<Optimum> optima = clusterOptima(runs);
  ASSERT_EQ(optima.size(), 3u);
  EXPECT_DOUBLE_EQ(optima[0].objective, 0.2658);  // lowest first
  EXPECT_EQ(optima[0].members, (std::vector<int>{1, 5, 2}));  // by objective, ties by index
  EXPECT_EQ(optima[0].verified, 2);                           // run 5 converged, not verified
  EXPECT_EQ(optima[0].best_verified, 1);
  EXPECT_EQ(optima[1].members, (std::vector<int>{3}));
  EXPECT_EQ(optima[2].members, (std::vector<int>{0, 4}));
  EXPECT_DOUBLE_EQ(optima[2].params(1), 5.0);
}

TEST(OptimumClusters, SeparatesEqualObjectivesWithDifferentDesigns) {
  // Within 1e-4 in objective, but the first parameter is 5 % of its bounds apart.
  const std::vector<Optimum> optima = clusterOptima({run(1.0, 0.10, 5.0), run(1.00001, 0.15, 5.0)});
  EXPECT_EQ(optima.size(), 2u);
  // The second parameter's tolerance is relative to its wider bounds: 0.005 of 10 is close.
  EXPECT_EQ(clusterOptima({run(1.0, 0.1, 5.0), run(1.0, 0.1, 5.005)}).size(), 1u);
  EXPECT_EQ(clusterOptima({run(1.0, 0.1, 5.0), run(1.0, 0.1, 5.02)}).size(), 2u);
  // A looser tolerance joins them.
  EXPECT_EQ(clusterOptima({run(1.0, 0.10, 5.0), run(1.00001, 0.15, 5.0)}, {1e-4, 0.1}).size(), 1u);
}

TEST(OptimumClusters, SeparatesObjectivesBeyondTheRelativeTolerance) {
  EXPECT_EQ(clusterOptima({run(100.0, 0.1, 5.0), run(100.02, 0.1, 5.0)}).size(), 2u);
  EXPECT_EQ(clusterOptima({run(100.0, 0.1, 5.0), run(100.005, 0.1, 5.0)}).size(), 1u);
}

TEST(OptimumClusters, LeavesOutFailedRunsAndNonFiniteObjectives) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Optimum> optima = clusterOptima({run(0.5, 0.1, 1.0, 1), run(nan, 0.1, 1.0, 3), run(0.7, 0.1, 1.0)});
  ASSERT_EQ(optima.size(), 1u);
  EXPECT_EQ(optima[0].members, (std::vector<int>{2}));
  EXPECT_TRUE(clusterOptima({}).empty());
}

TEST(OptimumClusters, MeasuresAnUnboundedParameterRelativeToItsValue) {
  RunSummary a = run(1.0, 0.1, 200.0), b = run(1.0, 0.1, 200.1), c = run(1.0, 0.1, 201.0);
  for (RunSummary* r : {&a, &b, &c}) r->problem.param_bounds.upper(1) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(clusterOptima({a, b}).size(), 1u);  // 0.1 apart: within 1e-3 of 200
  EXPECT_EQ(clusterOptima({a, c}).size(), 2u);  // 1 apart: not
}

}  // namespace
}  // namespace coopt::study
