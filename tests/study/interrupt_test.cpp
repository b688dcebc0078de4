// A solve and a study stopped by the caller's token (coopt/stop_token.h).
#include <gtest/gtest.h>

#include "coopt/study/solve.h"
#include "coopt/study/sweep.h"
#include "mass_rail/mass_rail.h"

namespace coopt::study {
namespace {

TEST(Interrupt, ASolveStoppedFromTheStartKeepsItsFirstIterate) {
  SolveOptions options;
  options.stop = StopToken::create();
  options.stop.requestStop();
  const SolveReport r = solve(mass_rail::makeProblem(), options);
  EXPECT_EQ(r.solver.status, SolverStatus::kInterrupted);
  EXPECT_EQ(r.solver.iterations, 0);
  ASSERT_TRUE(r.hasIterate());  // what failed.json is written from
  EXPECT_FALSE(r.good());
  EXPECT_TRUE(r.trajectory.x.allFinite());
  EXPECT_TRUE(r.sensitivities.empty());
}

TEST(Interrupt, AnUnrequestedTokenChangesNothing) {
  SolveOptions options;
  const SolveReport plain = solve(mass_rail::makeProblem(), options);
  options.stop = StopToken::create();
  const SolveReport with_token = solve(mass_rail::makeProblem(), options);
  ASSERT_TRUE(plain.good());
  EXPECT_EQ(with_token.solver.status, plain.solver.status);
  EXPECT_EQ(with_token.solver.iterations, plain.solver.iterations);
  EXPECT_EQ(with_token.solver.objective, plain.solver.objective);
}

// Stops the study's token once `stop_after` points are solved, as a signal would mid-study.
struct StoppingObserver : ContinuationObserver {
  StopToken stop;
  int stop_after = -1, solved_points = 0, kept_points = 0;
  void solved(const StudyPoint&, const SolveReport&, PointResult&) override {
    if (++solved_points == stop_after) stop.requestStop();
  }
  void kept(const StudyPoint&, const PointResult&) override { ++kept_points; }
};

// A sweep stopped after its second point ends there; resumed with those two rows and their
// solutions, it solves only the third and gives the rows of an uninterrupted sweep.
TEST(Interrupt, AStoppedSweepResumesToTheUninterruptedRows) {
  SolveSetup setup{mass_rail::makeProblem(), {}};
  const SweepSpec spec{"mass", 0.6, 1.2, 3, SweepMode::kLower};
  StoppingObserver plain;
  const SweepResult whole = sweep(setup, spec, plain);
  ASSERT_EQ(whole.results.size(), 3u);

  setup.options.stop = StopToken::create();
  StoppingObserver cutter;
  cutter.stop = setup.options.stop;
  cutter.stop_after = 2;
  const SweepResult cut = sweep(setup, spec, cutter);
  EXPECT_EQ(cut.results.size(), 2u);  // the third never started
  EXPECT_TRUE(interrupted(cut.points, cut.results));
  EXPECT_FALSE(interrupted(whole.points, whole.results));

  // The rows a resume reads back, and the solutions: re-solved here as the cut run solved
  // them (deterministic), where a command line reads them from the points' solution.json.
  setup.options.stop = StopToken::create();  // a fresh run's token
  FinishedPoints finished;
  for (const PointResult& r : cut.results) finished.rows[r.index] = r;
  int asked_for = -1;
  // Point 1 started from point 0's solution; to reproduce the uninterrupted point 2 exactly,
  // its start must be point 1's solution as the uninterrupted run had it.
  const SolveReport report0 = solve(pointSetup(setup, cut.points[0], nullptr));
  const WarmPoint point0{report0.trajectory, report0.multipliers};
  const SolveReport report1 = solve(pointSetup(setup, cut.points[1], &point0));
  const WarmPoint point1{report1.trajectory, report1.multipliers};
  finished.solution = [&](int index) {
    asked_for = index;
    return index == 1 ? point1 : point0;
  };
  StoppingObserver resumer;
  const SweepResult resumed = sweep(setup, spec, resumer, finished);
  EXPECT_EQ(resumer.kept_points, 2);
  EXPECT_EQ(resumer.solved_points, 1);
  EXPECT_EQ(asked_for, 1);  // the last converged point before the first one solved
  ASSERT_EQ(resumed.results.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(resumed.results[i].run.solver.objective, whole.results[i].run.solver.objective) << i;
    EXPECT_EQ(resumed.results[i].run.solver.iterations, whole.results[i].run.solver.iterations) << i;
    EXPECT_EQ(resumed.results[i].warm_from, whole.results[i].warm_from) << i;
    EXPECT_EQ(resumed.results[i].sensitivity, whole.results[i].sensitivity) << i;
  }
}

// A token requested before the study starts: nothing is solved.
TEST(Interrupt, AStudyStoppedBeforeItStartsSolvesNothing) {
  SolveSetup setup{mass_rail::makeProblem(), {}};
  setup.options.stop = StopToken::create();
  setup.options.stop.requestStop();
  StoppingObserver observer;
  const SweepResult s = sweep(setup, {"mass", 0.6, 1.2, 3, SweepMode::kLower}, observer);
  EXPECT_TRUE(s.results.empty());
  EXPECT_EQ(observer.solved_points, 0);
}

}  // namespace
}  // namespace coopt::study
