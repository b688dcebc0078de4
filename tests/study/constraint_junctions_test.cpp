// Junctions of constrained arcs (coopt/study/constraint_junctions.h) against the closed form
// of the brachistochrone above a floor: the cycloid meets the floor at its lowest point,
// t_j = pi sqrt(c / (2 g)) (brachistochrone_floor.h), and stays on it to the end.
#include "coopt/study/constraint_junctions.h"

#include <cmath>

#include <gtest/gtest.h>

#include "brachistochrone/brachistochrone.h"
#include "brachistochrone_floor/brachistochrone_floor.h"
#include "study/solve_with.h"

namespace coopt::study {
namespace {

std::vector<ConstraintJunction> junctionsOf(const TrajectoryProblem& p) {
  const SolveReport s = solveWith(p, p.defaults);
  EXPECT_TRUE(s.good()) << s.solver.message;
  return constraintJunctions(CollocatedTrajectory(p.plant, s.options.transcription, s.trajectory), p);
}

TEST(ConstraintJunctions, TheFloorIsReachedWhereTheCycloidBottomsOut) {
  namespace bf = brachistochrone_floor;
  const std::vector<ConstraintJunction> j = junctionsOf(bf::makeProblem());
  ASSERT_EQ(j.size(), 1u);  // the arc runs to t_f: no exit
  const double exact = bf::kPi * std::sqrt(bf::kFloorDepth / (2.0 * bf::kGravity));
  EXPECT_EQ(j[0].what, "path floor[0]");
  EXPECT_TRUE(j[0].entering);
  // The interior point creeps up to the floor; the estimate is good to 1e-4 s of 0.449 s
  // (measured 7e-5 at the default 40 intervals of lgl5).
  EXPECT_NEAR(j[0].time, exact, 1e-4);
  EXPECT_LE(j[0].bracket_start, j[0].time);
  EXPECT_LE(j[0].time, j[0].bracket_end);
}

TEST(ConstraintJunctions, AnUnconstrainedSlideHasNone) {
  EXPECT_TRUE(junctionsOf(brachistochrone::makeProblem()).empty());
}

}  // namespace
}  // namespace coopt::study
