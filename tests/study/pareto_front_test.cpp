// The Pareto front's pieces without solving: which points are dominated, and the
// epsilon settings that bound the second objective (checked through the settings parser).
#include "coopt/study/pareto_front.h"

#include <functional>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "mass_rail/mass_rail.h"
#include "coopt/io/settings.h"

namespace coopt::study {
namespace {

ParetoRow row(double f1, double f2, bool verified = true) {
  ParetoRow r;
  r.result.run.solver.status = SolverStatus::kSolveSucceeded;
  r.result.run.solver.objective = f1;
  r.result.run.verified = verified;
  r.f2 = f2;
  return r;
}

// An edit as the text the command line would give it.
std::string text(const ProblemEdit& e) { return io::settingText(e); }

std::string refusal(const std::function<void()>& f) {
  try {
    f();
    return "";
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
}

TEST(ParetoFront, DominatedIsNoWorseInBothAndBetterInOne) {
  const std::vector<bool> d = dominatedPoints({{1.0, 3.0},    // on the front
                                               {2.0, 2.0},    // on the front
                                               {3.0, 1.0},    // on the front
                                               {2.0, 2.5},    // worse F2 than (2, 2), same F1
                                               {3.5, 3.5},    // worse in both than all
                                               {2.0, 2.0}});  // equal to point 1: neither dominates
  EXPECT_EQ(d, (std::vector<bool>{false, false, false, true, true, false}));
  EXPECT_TRUE(dominatedPoints({}).empty());
}

TEST(ParetoFront, UnverifiedRowsAreNeitherOnTheFrontNorDominating) {
  std::vector<ParetoRow> rows{row(1.0, 1.0, false), row(2.0, 2.0), row(2.5, 1.5), row(3.0, 3.0)};
  markDominated(rows);
  EXPECT_FALSE(rows[0].onFront());
  EXPECT_FALSE(rows[0].dominated);  // it would dominate everything, had it been verified
  EXPECT_TRUE(rows[1].onFront());
  EXPECT_TRUE(rows[2].onFront());
  EXPECT_TRUE(rows[3].dominated);
  for (const ParetoRow& a : rows)  // the property the CLI test checks on a real front
    for (const ParetoRow& b : rows)
      if (a.onFront() && b.onFront()) {
        EXPECT_FALSE(b.result.run.solver.objective <= a.result.run.solver.objective && b.f2 <= a.f2 &&
                     (b.result.run.solver.objective < a.result.run.solver.objective || b.f2 < a.f2));
      }
}

TEST(ParetoMeasure, EpsilonSettingsStayWithinTheBounds) {
  TrajectoryProblem p = mass_rail::makeProblem();  // force in [-1, 1] N, mass in [0.5, 2] kg
  const ParetoMeasure peak = parseMeasure(p, "peak:force"), mass = parseMeasure(p, "mass");
  EXPECT_EQ(text(epsilonEdit(peak, p, 0.25)), "bounds.force=-0.25:0.25");
  EXPECT_EQ(text(epsilonEdit(peak, p, 3.0)), "bounds.force=-1:1");  // looser than the bounds: the bounds
  EXPECT_EQ(text(epsilonEdit(mass, p, 1.5)), "bounds.mass=0.5:1.5");
  EXPECT_EQ(text(epsilonEdit(mass, p, 0.5)), "bounds.mass=0.5:0.5");
  EXPECT_NE(refusal([&] { epsilonEdit(mass, p, 0.4); }).find("mass <= 0.4"), std::string::npos);
  EXPECT_NE(refusal([&] { epsilonEdit(peak, p, -0.1); }), "");

  // Each edit does what it says, and its text is one the settings parser takes back.
  SolveSetup s{p, {}};
  apply({epsilonEdit(peak, p, 0.25), epsilonEdit(mass, p, 1.5)}, s);
  EXPECT_EQ(s.problem.input_bounds.lower(0), -0.25);
  EXPECT_EQ(s.problem.input_bounds.upper(0), 0.25);
  EXPECT_EQ(s.problem.param_bounds.lower(0), 0.5);
  EXPECT_EQ(s.problem.param_bounds.upper(0), 1.5);
  SolveSetup t{p, {}};
  io::applySettings({io::parseSetting(text(epsilonEdit(peak, p, 0.25))), io::parseSetting(text(epsilonEdit(mass, p, 1.5)))}, t);
  EXPECT_EQ(t.problem.input_bounds.upper(0), 0.25);
  EXPECT_EQ(t.problem.param_bounds.upper(0), 1.5);
}

TEST(ParetoMeasure, AnUnknownMeasureNamesThoseThatExist) {
  const TrajectoryProblem p = mass_rail::makeProblem();
  const std::string message = refusal([&] { parseMeasure(p, "peak:torque"); });
  EXPECT_NE(message.find("peak:torque"), std::string::npos);
  EXPECT_NE(message.find("peak:force, mass"), std::string::npos);
}

TEST(ParetoMeasure, MeasuresASolution) {
  const TrajectoryProblem p = mass_rail::makeProblem();
  Trajectory t = linearGuess(3, 1.0, Eigen::Vector2d::Zero(), Eigen::Vector2d(1.0, 0.0), 1,
                             Eigen::VectorXd::Constant(1, 0.7));
  t.u << 0.2, -0.6, 0.4;
  EXPECT_EQ(measureValue(parseMeasure(p, "peak:force"), t), 0.6);
  EXPECT_EQ(measureValue(parseMeasure(p, "mass"), t), 0.7);
  EXPECT_EQ(defaultFrontEnd(parseMeasure(p, "mass"), p, 1.2), 0.5);  // its lower bound
  EXPECT_DOUBLE_EQ(defaultFrontEnd(parseMeasure(p, "peak:force"), p, 0.6), 0.06);
}

TEST(ParetoFront, PointsStepFromTheOptimumToTheEnd) {
  const TrajectoryProblem p = mass_rail::makeProblem();
  const std::vector<StudyPoint> points = paretoPoints(p, parseMeasure(p, "peak:force"), 1.0, 0.2, 5);
  ASSERT_EQ(points.size(), 5u);
  EXPECT_TRUE(points[0].edits.empty());  // the unconstrained optimum
  EXPECT_EQ(points[0].warm_from, -1);
  ASSERT_EQ(points[2].edits.size(), 1u);
  EXPECT_EQ(text(points[2].edits[0]), "bounds.force=-0.59999999999999998:0.59999999999999998");
  EXPECT_EQ(points[2].warm_from, 1);
  EXPECT_EQ(points[4].value, 0.2);
  EXPECT_NE(refusal([&] { paretoPoints(p, parseMeasure(p, "mass"), 1.0, 0.5, 1); }), "");
}

}  // namespace
}  // namespace coopt::study
