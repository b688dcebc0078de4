// bat_perch_robust against answers computed another way: each task re-solved alone, at its
// own best masses and at the other tasks' (the masses fixed), so that the shared solves can
// be checked by the definitions of "best weighted sum" and "best worst case".
#include "bat_perch_robust/bat_perch_robust.h"

#include <algorithm>
#include <iomanip>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "coopt/study/price_of_sharing.h"
#include "coopt/study/solve.h"

namespace coopt {
namespace {

// Ipopt's tolerance leaves ~1e-8 relative on each t_f; the comparisons allow 1e-6 s.
constexpr double kTolerance = 1e-6;

// Each solve once per process (ctest runs each test in its own).
const study::ProgramReport& weighted() {
  static const study::ProgramReport r = study::solve(bat_perch_robust::makeProblem(TaskCombination::kWeightedSum));
  return r;
}
const study::ProgramReport& worstCase() {
  static const study::ProgramReport r = study::solve(bat_perch_robust::makeProblem(TaskCombination::kWorstCase));
  return r;
}
const std::vector<study::SharingPrice>& prices() {
  static const std::vector<study::SharingPrice> p = study::priceOfSharing(bat_perch_robust::makeProblem(), weighted());
  return p;
}

double sum(const study::ProgramReport& r) {
  double s = 0.0;
  for (const auto& t : r.tasks) s += t.report.solver.objective;
  return s;
}
double worst(const study::ProgramReport& r) {
  double w = -std::numeric_limits<double>::infinity();
  for (const auto& t : r.tasks) w = std::max(w, t.report.solver.objective);
  return w;
}

TEST(BatPerchRobust, BothCombinationsConvergeAndEveryTaskVerifies) {
  for (const study::ProgramReport* r : {&weighted(), &worstCase()}) {
    ASSERT_TRUE(r->solver.converged()) << r->solver.message;
    ASSERT_EQ(r->tasks.size(), 3u);
    for (const auto& t : r->tasks) {
      EXPECT_TRUE(t.report.verified) << t.name << ": q_y error " << t.report.headline_error;
      // A task solved again at the fixed design gets it back through Ipopt's scaling, which
      // may round its last bit; a share of the shared solve is the design itself.
      const double tolerance = t.resolved_at_design ? 1e-15 : 0.0;
      EXPECT_LE((t.report.trajectory.p - r->params).cwiseAbs().maxCoeff(), tolerance * r->params.cwiseAbs().maxCoeff())
          << std::setprecision(17) << t.name << " does not carry the shared design: " << t.report.trajectory.p.transpose()
          << " against " << r->params.transpose() << (t.resolved_at_design ? " (re-solved)" : "");
    }
  }
  // The weighted objective is the sum of the tasks' t_f (weights 1).
  EXPECT_NEAR(weighted().solver.objective, sum(weighted()), 1e-12);
}

TEST(BatPerchRobust, TheTasksBestDesignsDifferSoSharingHasAPrice) {
  ASSERT_EQ(prices().size(), 3u);
  for (const auto& p : prices()) {
    EXPECT_TRUE(p.own_good) << p.task;
    EXPECT_GE(p.price(), -kTolerance) << p.task << " beat its own best design while sharing";
  }
  // The backspin start's wings are heavier than the thesis start's (10 g, Table 4.1's bound).
  EXPECT_GT(prices()[2].own_params(0) - prices()[0].own_params(0), 0.5e-3);
  // The thesis task alone is the thesis' problem: 265.79 ms at (10, 10, 30) g.
  EXPECT_NEAR(prices()[0].own, 0.265795, 1e-5);
}

// The shared design's sum is no worse than the sum at any task's own best masses, each task
// re-solved with those masses fixed.
TEST(BatPerchRobust, TheWeightedDesignBeatsEveryTasksOwnDesignOnTheSum) {
  const CoDesignProblem problem = bat_perch_robust::makeProblem();
  for (const auto& design : prices()) {
    double total = 0.0;
    for (const Task& task : problem.tasks) {
      const study::SolveReport r = study::solve(study::withFixedDesign(task.problem, design.own_params));
      // Converged is what the comparison needs: the objective of the collocated optimum.
      ASSERT_TRUE(r.solver.converged()) << task.name << " at " << design.task << "'s design: " << r.solver.message;
      total += r.solver.objective;
    }
    EXPECT_LE(sum(weighted()), total + kTolerance) << "at " << design.task << "'s own design";
  }
}

TEST(BatPerchRobust, TheWorstCaseDesignsWorstTaskIsNoWorseThanTheWeightedOnes) {
  EXPECT_LE(worst(worstCase()), worst(weighted()) + kTolerance);
  EXPECT_NEAR(worstCase().solver.objective, worst(worstCase()), 1e-6);
  // And the other way round for the sum.
  EXPECT_LE(sum(weighted()), sum(worstCase()) + kTolerance);
}

}  // namespace
}  // namespace coopt
