// A solve and a study stopped by the caller's token (coopt/stop_token.h).
#include <gtest/gtest.h>

#include "coopt/study/solve.h"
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

}  // namespace
}  // namespace coopt::study
