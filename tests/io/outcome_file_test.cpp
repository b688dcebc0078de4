#include "coopt/io/outcome_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <unistd.h>

#include <gtest/gtest.h>


namespace coopt::io {
namespace {

namespace fs = std::filesystem;

fs::path freshDirectory(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("coopt_run_outcome_" + name + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

study::SolveReport record() {
  study::SolveReport r;
  r.problem.name = "bat_perch";
  r.solver.status = SolverStatus::kSolveSucceeded;
  r.problem.param_names = {"alpha_fl", "alpha_t", "alpha_m"};  // not alphabetical: the order must survive
  r.trajectory.t = Eigen::Vector2d(0.0, 0.2658);
  r.trajectory.p = Eigen::Vector3d(0.01, 0.01, 0.03);
  r.problem.param_bounds.lower = Eigen::Vector3d(0.01, 0.0025, -std::numeric_limits<double>::infinity());
  r.problem.param_bounds.upper = Eigen::Vector3d(0.04, 0.01, 0.03);
  r.solver.objective = 0.2658;
  r.problem.objective_display_unit = "ms";
  r.problem.objective_display_scale = 1e3;
  r.problem.param_unit = "g";
  r.problem.param_display_scale = 1e3;
  r.solver.iterations = 40;
  r.verified = true;
  r.headline_error = 8e-6;
  return r;
}

TEST(RunOutcome, ReadsBackWhatTheOutcomeFileWrote) {
  const fs::path dir = freshDirectory("roundtrip");
  writeOutcomeFile(study::summarize(record()), 0, {{"study", "multistart"}, {"start", "3"}}, dir.string());
  const RunOutcome o = readOutcomeFile(dir.string());
  EXPECT_EQ(o.run.problem.name, "bat_perch");
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_TRUE(o.run.good());
  EXPECT_EQ(o.run.solver.status, SolverStatus::kSolveSucceeded);
  EXPECT_EQ(o.run.solver.iterations, 40);
  EXPECT_DOUBLE_EQ(o.run.solver.objective, 0.2658);
  EXPECT_DOUBLE_EQ(o.run.final_time, 0.2658);
  EXPECT_EQ(o.run.problem.objective_display_unit, "ms");
  EXPECT_EQ(o.run.problem.param_names, (std::vector<std::string>{"alpha_fl", "alpha_t", "alpha_m"}));
  EXPECT_DOUBLE_EQ(o.run.params(2), 0.03);
  const Box& b = o.run.problem.param_bounds;
  EXPECT_DOUBLE_EQ(b.lower(1), 0.0025);
  EXPECT_TRUE(std::isinf(b.lower(2)) && b.lower(2) < 0.0);  // an unbounded side
  EXPECT_EQ(o.labels.at("start"), "3");
  EXPECT_EQ(o.dir, fs::absolute(dir).lexically_normal().string());
  fs::remove_all(dir);
}

TEST(RunOutcome, KeepsAFailedRunThatStoppedBeforeItsFirstIterate) {
  study::SolveReport r = record();
  r.trajectory = Trajectory{};  // no point, no design
  r.solver.status = SolverStatus::kInvalidNumberDetected;
  r.solver.objective = std::numeric_limits<double>::quiet_NaN();
  r.verified = false;
  const fs::path dir = freshDirectory("failed");
  writeOutcomeFile(study::summarize(r), 1, {}, dir.string());
  const RunOutcome o = readOutcomeFile(dir.string());
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_FALSE(o.run.solver.converged());
  EXPECT_EQ(o.run.solver.status, SolverStatus::kInvalidNumberDetected);
  EXPECT_TRUE(std::isnan(o.run.solver.objective));
  EXPECT_TRUE(std::isnan(o.run.final_time));
  EXPECT_TRUE(std::isnan(o.run.params(0)));
  fs::remove_all(dir);
}

TEST(RunOutcome, NamesTheFileAndTheFieldThatIsWrong) {
  const fs::path dir = freshDirectory("bad");
  fs::create_directories(dir);
  try {
    readOutcomeFile(dir.string());
    ADD_FAILURE() << "a folder without outcome.json was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("outcome.json: no such file"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "outcome.json") << R"({"problem": "bat_perch"})";
  try {
    readOutcomeFile(dir.string());
    ADD_FAILURE() << "an outcome.json without status was read";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no field 'status'"), std::string::npos) << e.what();
  }
  int missing = 0;
  EXPECT_THROW(collectOutcomes({(dir / "nowhere").string()}, missing), std::invalid_argument);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace coopt::io
