// A saved solution reads back bit for bit: a resumed study warm-starts its next point from
// the saved solution of the last finished one, and must start where an uninterrupted run
// started from the report in memory.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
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

// The multipliers too, with the layout they index: a resumed study and --init start the
// duals where the solve in memory would have.
TEST(SolutionRoundTrip, TheMultipliersReadBackExactlyWithTheirLayout) {
  const TrajectoryProblem problem = mass_rail::makeProblem();
  const study::SolveReport r = study::solve(problem);
  ASSERT_TRUE(r.good());
  ASSERT_TRUE(r.multipliers);
  const fs::path dir = fs::temp_directory_path() / ("coopt_round_trip_duals_" + std::to_string(::getpid()));
  writeSolutionFiles(r, dir.string());
  std::ifstream in(dir / "solution.json");
  std::ostringstream text;
  text << in.rdbuf();
  fs::remove_all(dir);
  const study::WarmPoint back = parseSolution(text.str(), "solution.json", problem);
  ASSERT_TRUE(back.multipliers);
  const study::SolutionMultipliers &m = *back.multipliers, &original = *r.multipliers;
  EXPECT_TRUE(m.values.constraints == original.values.constraints);
  EXPECT_TRUE(m.values.lower == original.values.lower);
  EXPECT_TRUE(m.values.upper == original.values.upper);
  EXPECT_TRUE(study::sameLayout(m.layout, original.layout));
  EXPECT_EQ(m.layout.variables, original.values.lower.size());
  EXPECT_EQ(m.layout.constraints, original.values.constraints.size());
  EXPECT_TRUE(back.trajectory.x == r.trajectory.x);
  // Some multiplier is not zero (a bang-bang force rides its bounds), or the test proves little.
  EXPECT_GT(original.values.upper.lpNorm<Eigen::Infinity>() + original.values.lower.lpNorm<Eigen::Infinity>(), 0.0);

  // A file written before the multipliers were saved reads as a trajectory without them.
  nlohmann::json j = nlohmann::json::parse(text.str());
  j.erase("multipliers");
  EXPECT_FALSE(parseSolution(j.dump(), "old.json", problem).multipliers);
  // A damaged section is refused by name, not half read.
  j = nlohmann::json::parse(text.str());
  j["multipliers"]["lower_bounds"].erase(0);
  try {
    parseSolution(j.dump(), "damaged.json", problem);
    ADD_FAILURE() << "a short lower_bounds was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("multipliers.lower_bounds"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace coopt::io
