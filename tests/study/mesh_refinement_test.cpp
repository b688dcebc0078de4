// Mesh refinement (coopt/study/mesh_refinement.h): the split rule, and refinement to a
// tolerance on the brachistochrone against its closed form.
#include "coopt/study/mesh_refinement.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "brachistochrone/brachistochrone.h"

namespace coopt::study {
namespace {

TEST(MeshRefinement, SplitsAnIntervalByItsPredictedErrorAndNoOther) {
  // (1e-3 / 1e-6)^(1/4) = 5.6: six parts wanted, four allowed; 1e-9 is within the tolerance.
  EXPECT_EQ(refinedMesh({0.0, 0.5, 1.0}, {1e-3, 1e-9}, 1e-6, 4, 4),
            (std::vector<double>{0.0, 0.125, 0.25, 0.375, 0.5, 1.0}));
  // (8e-6 / 1e-6)^(1/3) = 2: halved.
  EXPECT_EQ(refinedMesh({0.0, 0.5, 1.0}, {1e-9, 8e-6}, 1e-6, 3, 4), (std::vector<double>{0.0, 0.5, 0.75, 1.0}));
  EXPECT_EQ(refinedMesh({0.0, 1.0}, {1e-9}, 1e-6, 4, 4), (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(refinedMesh({0.0, 1.0}, {NAN}, 1e-6, 4, 3), (std::vector<double>{0.0, 1.0 / 3, 2.0 / 3, 1.0}));
  EXPECT_THROW(refinedMesh({0.0, 1.0}, {1.0, 2.0}, 1e-6, 4, 4), std::invalid_argument);
  EXPECT_EQ(residualOrder(Transcription::kHermiteSimpson), 4);
  EXPECT_EQ(residualOrder(Transcription::kLobatto5), 6);
}

TEST(MeshRefinement, MeetsTheToleranceAndTheClosedForm) {
  SolveSetup setup{brachistochrone::makeProblem(), {}};
  CollocationOptions c = setup.problem.defaults;
  c.knots = 6;
  setup.options.collocation = c;
  RefinementOptions r;
  r.tolerance = 1e-8;
  const SolveReport s = refineMesh(setup, r);
  ASSERT_TRUE(s.good()) << s.solver.message;
  EXPECT_TRUE(meetsTolerance(s, r.tolerance)) << s.residual.max;
  ASSERT_GE(s.refinement.size(), 2u);
  EXPECT_EQ(s.refinement.front().intervals, 5);
  EXPECT_EQ(s.refinement.back().intervals, s.options.knots - 1);
  for (size_t k = 1; k < s.refinement.size(); ++k) EXPECT_GT(s.refinement[k].intervals, s.refinement[k - 1].intervals);
  EXPECT_LE(s.refinement.back().worst, r.tolerance);
  // The closed form (a cycloid, brachistochrone.h) to the refined mesh's accuracy.
  EXPECT_NEAR(s.solver.objective, s.problem.reference.value, 1e-6 * s.problem.reference.value);
}

TEST(MeshRefinement, StopsAtItsLimitsAndRefusesABadTolerance) {
  SolveSetup setup{brachistochrone::makeProblem(), {}};
  RefinementOptions r;
  r.tolerance = 1e-15;
  r.max_passes = 2;
  const SolveReport s = refineMesh(setup, r);
  EXPECT_EQ(s.refinement.size(), 2u);
  EXPECT_FALSE(meetsTolerance(s, r.tolerance));
  r.max_passes = 8;
  r.max_intervals = 30;
  EXPECT_LE(refineMesh(setup, r).options.knots - 1, 30);
  r.tolerance = 0.0;
  EXPECT_THROW(refineMesh(setup, r), std::invalid_argument);
}

}  // namespace
}  // namespace coopt::study
