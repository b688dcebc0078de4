// The front of cart_sprint_cruise's cruise against its sprint, against the closed forms of
// cart_sprint_cruise/cart_sprint_cruise.h: each point's motor mass s(eps) and sprint time.
#include "coopt/study/task_front.h"

#include <cmath>

#include <gtest/gtest.h>

#include "cart_sprint_cruise/cart_sprint_cruise.h"
#include "cart_sprint_cruise/cart_sprint_cruise_plant.h"

namespace coopt {
namespace {

using namespace cart_sprint_cruise;

// The sprint's bang-bang on N intervals of first-order hold (mass_rail_test.cpp's ramp):
// T = t* / sqrt(1 - 4 / (3 N^2)).
double collocatedSprint(double s, int knots) {
  const double n = knots - 1;
  return sprintTime(s) / std::sqrt(1.0 - 4.0 / (3.0 * n * n));
}

// The motor mass at which the cruise's effort is eps: E(s) = 12 d^2 (m_0 + s)^2 / T^3.
double motorForEffort(double eps) {
  return std::sqrt(eps * kCruiseTime * kCruiseTime * kCruiseTime / 12.0) / kDistance - kCartMass;
}

TEST(TaskFront, CruiseAgainstSprintFollowsTheClosedForm) {
  const CoDesignProblem problem = makeProblem();
  const int knots = problem.tasks[0].problem.defaults.knots;
  const study::TaskFront front = study::taskFront(problem, "cruise", 5);
  ASSERT_EQ(front.points.size(), 5u);
  // The ends: the sprint's best motor (the upper bound) and the cruise's (the lower).
  EXPECT_NEAR(front.points.front().report.params(0), kMotorHi, 1e-6);
  EXPECT_NEAR(front.points.front().constrained, cruiseEffort(kMotorHi), 1e-6);
  EXPECT_NEAR(front.points.back().report.params(0), kMotorLo, 1e-6);
  EXPECT_NEAR(front.points.back().constrained, cruiseEffort(kMotorLo), 1e-6);
  double last_others = 0.0;
  for (const study::TaskFrontPoint& p : front.points) {
    ASSERT_TRUE(p.good()) << "eps " << p.epsilon << ": " << p.report.solver.message;
    const double s = p.report.params(0);
    EXPECT_NEAR(p.others, collocatedSprint(s, knots), 1e-6) << "eps " << p.epsilon;
    EXPECT_NEAR(p.constrained, cruiseEffort(s), 1e-6) << "eps " << p.epsilon;
    if (std::isfinite(p.epsilon) && &p != &front.points.back()) {
      EXPECT_NEAR(s, motorForEffort(p.epsilon), 1e-6) << "the bound is active at its closed form";
    }
    EXPECT_GE(p.others, last_others - 1e-9) << "the sprint slows as the cruise's effort is bounded";
    last_others = p.others;
  }
}

// Between the ends each point starts from the one before it (the first from the first end's
// point alone) and lands where a start from the guesses does, in fewer iterations.
TEST(TaskFront, EachPointStartsFromTheOneBeforeAndLandsWhereTheGuessesDo) {
  const CoDesignProblem problem = makeProblem();
  const study::TaskFront warm = study::taskFront(problem, "cruise", 6);
  const study::TaskFront cold = study::taskFront(problem, "cruise", 6, {}, false);
  ASSERT_EQ(warm.points.size(), cold.points.size());
  int warm_iterations = 0, cold_iterations = 0;
  for (size_t i = 0; i < warm.points.size(); ++i) {
    const study::ProgramReport& w = warm.points[i].report;
    const study::ProgramReport& c = cold.points[i].report;
    ASSERT_TRUE(w.good() && c.good()) << "point " << i;
    EXPECT_NEAR(w.params(0), c.params(0), 1e-6) << "point " << i;
    EXPECT_NEAR(warm.points[i].others, cold.points[i].others, 1e-7) << "point " << i;
    const bool between = i > 0 && i + 1 < warm.points.size();
    EXPECT_EQ(w.start.warm, between) << "point " << i;
    EXPECT_EQ(w.start.with_multipliers, between && i > 1) << "point " << i;  // the first end has no eps row
    EXPECT_FALSE(w.start.fell_back || c.start.warm) << "point " << i;
    if (between) {
      warm_iterations += w.solver.iterations;
      cold_iterations += c.solver.iterations;
    }
  }
  EXPECT_LT(warm_iterations, cold_iterations);
}

// A shared solve from its own optimum and multipliers stays there; a start of another size
// is not used.
TEST(TaskFront, ASharedSolveFromItsOwnOptimumStaysThere) {
  CoDesignProblem bounded = makeProblem();
  bounded.tasks[1].objective_upper = 1.0;
  const study::ProgramReport first = study::solve(bounded);
  ASSERT_TRUE(first.good());
  const study::ProgramStart own{first.z, first.multipliers};
  const study::ProgramReport again = study::solve(bounded, {}, &own);
  ASSERT_TRUE(again.good());
  EXPECT_TRUE(again.start.warm && again.start.with_multipliers && !again.start.fell_back);
  EXPECT_LE(again.solver.iterations, 2);
  EXPECT_NEAR(again.solver.objective, first.solver.objective, 1e-9 * std::abs(first.solver.objective));
  const study::ProgramStart short_start{first.z.head(3), first.multipliers};
  const study::ProgramReport cold = study::solve(bounded, {}, &short_start);
  EXPECT_FALSE(cold.start.warm);
  EXPECT_EQ(cold.solver.iterations, first.solver.iterations);
}

TEST(TaskFront, RefusesWhatIsNoFront) {
  EXPECT_THROW(study::taskFront(makeProblem(), "nosuch", 5), std::invalid_argument);
  EXPECT_THROW(study::taskFront(makeProblem(), "cruise", 1), std::invalid_argument);
}

}  // namespace
}  // namespace coopt
