#include "coopt/io/solution_reader.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "coopt/io/solution_files.h"
#include "mass_rail/mass_rail.h"

namespace coopt::io {
namespace {

namespace fs = std::filesystem;

class SolutionReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per test and process: ctest -j runs this fixture's tests side by side, and
    // gtest's random seed is the same in each of them.
    dir_ = fs::temp_directory_path() / ("coopt_reader_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                                        "_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    record_.problem.name = "mass_rail";
    record_.solver.status = SolverStatus::kSolveSucceeded;
    record_.problem.state_names = {"q", "v"};
    record_.problem.input_names = {"force"};
    record_.problem.param_names = {"mass"};
    record_.trajectory = linearGuess(5, 1.4, Eigen::Vector2d::Zero(), Eigen::Vector2d(1.0, 0.0), 1,
                                     Eigen::VectorXd::Constant(1, 0.5));
    record_.trajectory.u.col(0).setLinSpaced(1.0, -1.0);
    writeSolutionFiles(record_, dir_.string());
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path() const { return (dir_ / "solution.json").string(); }
  void write(const std::string& text) const { std::ofstream(path()) << text; }
  // The message of the refusal, or "" if the file was accepted.
  std::string refusal(const TrajectoryProblem& p) const {
    try {
      readSolutionTrajectory(path(), p);
      return "";
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
  }
  fs::path dir_;
  study::SolveReport record_;
};

TEST_F(SolutionReaderTest, ReadsBackWhatWasWritten) {
  const Trajectory tr = readSolutionTrajectory(path(), mass_rail::makeProblem());
  EXPECT_EQ((tr.t - record_.trajectory.t).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((tr.x - record_.trajectory.x).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((tr.u - record_.trajectory.u).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(tr.p(0), 0.5);
}

TEST_F(SolutionReaderTest, RefusesAnotherProblemsSolution) {
  TrajectoryProblem other = mass_rail::makeProblem();
  other.name = "another";
  EXPECT_NE(refusal(other).find("a solution of 'mass_rail', not of 'another'"), std::string::npos);
}

TEST_F(SolutionReaderTest, RefusesDamagedFilesByName) {
  const TrajectoryProblem p = mass_rail::makeProblem();
  write("{\n  \"problem\": \"mass_rail\",\n  \"t\": [0, 1,\n");
  EXPECT_NE(refusal(p).find("is not JSON (line 4"), std::string::npos) << refusal(p);
  write(R"({"problem": "mass_rail", "state_names": ["q", "v"], "input_names": ["force"], "param_names": ["mass"]})");
  EXPECT_NE(refusal(p).find("no field \"t\""), std::string::npos) << refusal(p);
  write(R"({"problem": "mass_rail", "state_names": ["v", "q"], "input_names": ["force"], "param_names": ["mass"]})");
  EXPECT_NE(refusal(p).find("state_names[0] is not \"q\""), std::string::npos) << refusal(p);
  write(R"({"problem": "mass_rail", "state_names": ["q", "v"], "input_names": ["force"], "param_names": ["mass"],
            "t": [0, 1], "x": [[0, 0], [1, null]], "u": [[1], [-1]], "params": [0.5]})");
  EXPECT_NE(refusal(p).find("x[1][1] is not a number"), std::string::npos) << refusal(p);
  write(R"({"problem": "mass_rail", "state_names": ["q", "v"], "input_names": ["force"], "param_names": ["mass"],
            "t": [0, 1], "x": [[0, 0]], "u": [[1], [-1]], "params": [0.5]})");
  EXPECT_NE(refusal(p).find("x needs a row per entry of t"), std::string::npos) << refusal(p);
  write(R"({"problem": "mass_rail", "state_names": ["q", "v"], "input_names": ["force"], "param_names": ["mass"],
            "t": [0, 2, 1], "x": [[0, 0], [1, 0], [1, 0]], "u": [[1], [-1], [0]], "params": [0.5]})");
  EXPECT_NE(refusal(p).find("t decreases at entry 2"), std::string::npos) << refusal(p);
  // Regression (the settings fuzzer's find, same parser): a number beyond double's range.
  write(R"({"problem": "mass_rail", "t": [0, 2e410]})");
  EXPECT_NE(refusal(p).find("is not usable JSON"), std::string::npos) << refusal(p);
  fs::remove(path());
  EXPECT_NE(refusal(p).find("cannot be read"), std::string::npos) << refusal(p);
}

}  // namespace
}  // namespace coopt::io
