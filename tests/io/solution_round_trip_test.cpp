// A saved solution reads back bit for bit: a resumed study warm-starts its next point from
// the saved solution of the last finished one, and must start where an uninterrupted run
// started from the report in memory.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "coopt/io/solution_files.h"
#include "coopt/io/solution_reader.h"
#include "coopt/study/solve.h"
#include "mass_rail/mass_rail.h"

namespace coopt::io {
namespace {

namespace fs = std::filesystem;

TEST(SolutionRoundTrip, ASavedTrajectoryReadsBackExactly) {
  const TrajectoryProblem problem = mass_rail::makeProblem();
  const study::SolveReport r = study::solve(problem);
  ASSERT_TRUE(r.good());
  const fs::path dir = fs::temp_directory_path() / ("coopt_round_trip_" + std::to_string(::getpid()));
  writeSolutionFiles(r, dir.string());
  const Trajectory back = readSolutionTrajectory((dir / "solution.json").string(), problem);
  fs::remove_all(dir);
  // Exact equality, not a tolerance: the text must hold every bit.
  EXPECT_TRUE(back.t == r.trajectory.t);
  EXPECT_TRUE(back.x == r.trajectory.x);
  EXPECT_TRUE(back.u == r.trajectory.u);
  EXPECT_TRUE(back.p == r.trajectory.p);
  // And a solve started from either starts the same: the same iterations and objective.
  study::SolveOptions from_memory, from_file;
  from_memory.warm_start = r.trajectory;
  from_file.warm_start = back;
  auto edited = problem;
  edited.param_bounds.lower(0) *= 1.1;  // a neighbouring point, as a sweep's next one
  const study::SolveReport a = study::solve(edited, from_memory), b = study::solve(edited, from_file);
  EXPECT_EQ(a.solver.iterations, b.solver.iterations);
  EXPECT_EQ(a.solver.objective, b.solver.objective);
}

}  // namespace
}  // namespace coopt::io
