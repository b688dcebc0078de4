// A sweep and a Pareto front solved through the library, on the mass rail, whose optimum is
// known in closed form for any mass and any force limit: t*(m, F) = 2 sqrt(d m / F).
#include "coopt/study/sweep.h"

#include <cmath>

#include <gtest/gtest.h>

#include "coopt/study/pareto.h"
#include "mass_rail/mass_rail.h"

namespace coopt::study {
namespace {

double closedForm(double mass, double force) { return 2.0 * std::sqrt(mass_rail::kDistance * mass / force); }

// Counts what the studies show their observer.
struct Counter : ContinuationObserver {
  int solved_points = 0;
  void solved(const StudyPoint&, const SolveReport&, PointResult& result) override {
    ++solved_points;
    EXPECT_FALSE(std::isnan(result.sensitivity) && result.converged() && expect_sensitivity);
  }
  bool expect_sensitivity = false;
};

TEST(Sweep, FollowsTheClosedFormAndItsSlope) {
  const SolveSetup setup{mass_rail::makeProblem(), {}};
  Counter counter;
  counter.expect_sensitivity = true;  // set before the observer sees the point
  const SweepResult s = sweep(setup, {"mass", 0.5, 2.0, 3, SweepMode::kFix}, counter);
  ASSERT_EQ(s.results.size(), 3u);
  EXPECT_EQ(counter.solved_points, 3);
  EXPECT_TRUE(s.worse.empty());
  for (const PointResult& r : s.results) {
    ASSERT_TRUE(r.verified()) << r.index;
    const double m = r.value, t = closedForm(m, mass_rail::kMaxForce);
    EXPECT_NEAR(r.run.solver.objective, t, 0.01 * t) << "m = " << m;  // 21 knots: an O(h^2) error
    EXPECT_NEAR(r.sensitivity, t / (2.0 * m), 0.02 * t / (2.0 * m)) << "m = " << m;  // dt*/dm
  }
}

TEST(Sweep, FlagsAWorseOptimumAtALooserBound) {
  auto row = [](int index, double objective) {
    PointResult r;
    r.index = index;
    r.run.solver.status = SolverStatus::kSolveSucceeded;
    r.run.verified = true;
    r.run.solver.objective = objective;
    return r;
  };
  const SweepSpec upward{"mass", 1.0, 2.0, 3, SweepMode::kUpper};  // each bound looser than the last
  const std::vector<WorseLocalOptimum> w = worseLocalOptima(upward, {row(0, 3.0), row(1, 2.0), row(2, 2.5)});
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].point, 2);
  EXPECT_EQ(w[0].better, 1);
  EXPECT_TRUE(worseLocalOptima({"mass", 1.0, 2.0, 3, SweepMode::kFix}, {row(0, 3.0), row(1, 2.0), row(2, 2.5)}).empty());
}

TEST(ParetoFront, TracesTheClosedFormOfTimeAgainstForce) {
  const SolveSetup setup{mass_rail::makeProblem(), {}};
  const ParetoMeasure force = parseMeasure(setup.problem, "peak:force");
  const ParetoAnchor anchor = solveParetoAnchor(setup, force);
  ASSERT_TRUE(anchor.row.result.verified());
  EXPECT_NEAR(anchor.start, mass_rail::kMaxForce, 1e-6);  // bang-bang: the force rides its bound
  const std::vector<StudyPoint> points = paretoPoints(setup.problem, force, anchor.start, 0.1, 3);
  Counter counter;
  const std::vector<ParetoRow> rows = solveParetoFront(setup, force, anchor, points, counter);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(counter.solved_points, 2);  // the anchor is not shown again
  for (const ParetoRow& r : rows) {
    ASSERT_TRUE(r.onFront()) << r.result.index;
    const double t = closedForm(mass_rail::kMassLo, r.f2);  // the lightest cart at that force
    EXPECT_NEAR(r.result.run.solver.objective, t, 0.01 * t) << "F <= " << r.result.value;
    EXPECT_NEAR(r.f2, r.result.value, 1e-6);  // the epsilon is active
  }
}

}  // namespace
}  // namespace coopt::study
