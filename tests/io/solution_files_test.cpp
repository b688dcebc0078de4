#include "coopt/io/solution_files.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace coopt::io {
namespace {

using study::DrawingFrame;
using study::SolveReport;

namespace fs = std::filesystem;

SolveReport sample() {
  SolveReport r;
  r.problem.name = "sample";
  r.solver.status = SolverStatus::kSolveSucceeded;
  r.problem.state_names = {"q", "v"};
  r.problem.input_names = {"u"};
  r.problem.param_names = {"m"};
  r.trajectory.t = Eigen::Vector3d(0.0, 0.5, 1.0);
  r.trajectory.x = Eigen::MatrixXd::Random(3, 2);
  r.trajectory.u = Eigen::MatrixXd::Random(3, 1);
  r.trajectory.p = Eigen::VectorXd::Constant(1, 0.25);
  r.param_spread = Eigen::VectorXd::Zero(1);
  r.verification.max_state_error = Eigen::Vector2d(1e-6, 2e-6);
  r.verification.final_state_error = Eigen::Vector2d(3e-7, 4e-7);
  r.problem.headline_state = "q";
  r.headline_error = 1e-6;
  r.verified = true;
  r.problem.state_bounds = Box{Eigen::Vector2d(-1.0, -2.0), Eigen::Vector2d(1.0, 2.0)};
  r.problem.input_bounds = Box{Eigen::VectorXd::Constant(1, -3.0), Eigen::VectorXd::Constant(1, 3.0)};
  r.problem.param_bounds = Box{Eigen::VectorXd::Constant(1, 0.1), Eigen::VectorXd::Constant(1, 0.5)};
  r.verification.sample_t = Eigen::Vector2d(0.0, 1.0);
  r.verification.sample_x = Eigen::MatrixXd::Random(2, 2);
  r.verification.sample_x_collocation = Eigen::MatrixXd::Random(2, 2);
  r.solver.objective = 1.0;
  r.problem.reference = {0.9, ReferenceKind::kPublished, 0.05, "a paper"};
  r.frames = {DrawingFrame{0.5, {Body{"cart", {Eigen::Vector2d(0.1, 0.0), Eigen::Vector2d(0.3, 0.2)}, true}}}};
  return r;
}

TEST(SolutionFiles, WritesJsonAndCsvWithoutLeftovers) {
  const fs::path dir = fs::temp_directory_path() / "coopt_solution_files_test";
  fs::remove_all(dir);
  const SolveReport r = sample();
  writeSolutionFiles(r, (dir / "nested").string());
  std::ifstream in(dir / "nested" / "solution.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["problem"], "sample");
  EXPECT_EQ(j["status"], "Solve_Succeeded");
  EXPECT_DOUBLE_EQ(j["final_time"].get<double>(), 1.0);
  EXPECT_EQ(j["x"].size(), 3u);
  EXPECT_DOUBLE_EQ(j["x"][2][1].get<double>(), r.trajectory.x(2, 1));
  EXPECT_DOUBLE_EQ(j["u"][1][0].get<double>(), r.trajectory.u(1, 0));
  EXPECT_DOUBLE_EQ(j["params"][0].get<double>(), 0.25);
  EXPECT_EQ(j["state_names"][1], "v");
  EXPECT_DOUBLE_EQ(j["verification"]["headline_error"].get<double>(), 1e-6);
  EXPECT_EQ(j["reference"]["kind"], "published");
  EXPECT_NEAR(j["reference"]["error"].get<double>(), 0.1, 1e-12);  // J - reference
  // What the figures need: bounds, the re-simulation's samples, the drawing's frames.
  EXPECT_DOUBLE_EQ(j["bounds"]["state_upper"][1].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(j["bounds"]["param_lower"][0].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(j["resimulation"]["x"][1][0].get<double>(), r.verification.sample_x(1, 0));
  EXPECT_DOUBLE_EQ(j["resimulation"]["x_collocation"][0][1].get<double>(), r.verification.sample_x_collocation(0, 1));
  EXPECT_DOUBLE_EQ(j["drawing"]["frames"][0]["t"].get<double>(), 0.5);
  EXPECT_EQ(j["drawing"]["frames"][0]["bodies"][0]["name"], "cart");
  EXPECT_TRUE(j["drawing"]["frames"][0]["bodies"][0]["filled"].get<bool>());
  EXPECT_DOUBLE_EQ(j["drawing"]["frames"][0]["bodies"][0]["points"][1][1].get<double>(), 0.2);
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir / "nested")) {
    ++files;
    EXPECT_NE(e.path().filename().string().front(), '.') << "temporary file left behind";
  }
  EXPECT_EQ(files, 2);
  std::ifstream csv(dir / "nested" / "trajectory.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "t,q,v,u");
  fs::remove_all(dir);
}

TEST(SolutionFiles, UnwritableDirectoryIsAClearError) {
  const fs::path file = fs::temp_directory_path() / "coopt_not_a_directory";
  std::ofstream(file) << "x";
  try {
    writeSolutionFiles(sample(), file.string());
    FAIL() << "wrote into a file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("coopt_not_a_directory"), std::string::npos);
  }
  fs::remove(file);
}

}  // namespace
}  // namespace coopt::io
