// --init's document carries its multipliers to the solve (coopt/io/solve_request.h): used
// on the same layout, where they start Ipopt at the optimum, carried to another mesh of the
// same transcription, and said unused on another transcription.
#include "coopt/io/solve_request.h"

#include <gtest/gtest.h>

#include "builtin_problems.h"
#include "coopt/io/solution_files.h"

namespace coopt::io {
namespace {

TEST(SolveRequest, InitPassesTheSavedMultipliersWhenTheLayoutMatches) {
  SolveRequest cold;
  cold.problem = "mass_rail";
  const study::SolveReport first = study::solve(prepareSolve(builtinProblems(), cold));
  ASSERT_TRUE(first.good());
  ASSERT_TRUE(first.multipliers);

  SolveRequest warm = cold;
  warm.init_document = solutionDocument(first);
  const study::SolveSetup setup = prepareSolve(builtinProblems(), warm);
  ASSERT_TRUE(setup.options.warm_multipliers);
  EXPECT_TRUE(setup.options.warm_multipliers->values.lower == first.multipliers->values.lower);
  const study::SolveReport again = study::solve(setup);
  ASSERT_TRUE(again.good());
  EXPECT_TRUE(again.start.with_multipliers);
  EXPECT_FALSE(again.start.multipliers_unused);
  EXPECT_LT(again.solver.iterations, first.solver.iterations);
  EXPECT_NEAR(again.solver.objective / first.solver.objective, 1.0, 1e-9);

  // The same document on another mesh: the trajectory is resampled, the multipliers carried.
  warm.knots = 31;
  const study::SolveReport finer = study::solve(prepareSolve(builtinProblems(), warm));
  ASSERT_TRUE(finer.good());
  EXPECT_TRUE(finer.start.with_multipliers);
  EXPECT_TRUE(finer.start.multipliers_mapped);
  EXPECT_FALSE(finer.start.multipliers_unused);

  // On another transcription they index other rows: left out.
  warm.transcription = "lgl3";
  const study::SolveReport other = study::solve(prepareSolve(builtinProblems(), warm));
  ASSERT_TRUE(other.solver.converged());  // (not verified: a bang-bang force on 31 knots)
  EXPECT_FALSE(other.start.with_multipliers || other.start.multipliers_mapped);
  EXPECT_TRUE(other.start.multipliers_unused);
}

}  // namespace
}  // namespace coopt::io
