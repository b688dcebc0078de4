// The bat perch's sensitivity report (coopt/design_sensitivity.h) against finite-difference
// re-solves: each bound or constant moved by +-delta, re-solved warm from the optimum, the
// optima differenced. Issue 8 asks for agreement within 5 %.
#include <cmath>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "bat_perch/bat_perch.h"
#include "coopt/phase_collocation.h"
#include "coopt/ipopt_solver.h"
#include "study/solve_with.h"

namespace coopt {
namespace {

constexpr double kGram = 1e-3;

const ParameterSensitivity& find(const std::vector<ParameterSensitivity>& all, const std::string& name) {
  for (const ParameterSensitivity& s : all)
    if (s.name == name) return s;
  throw std::runtime_error("no sensitivity named " + name);
}

// The optimal t_f of `problem`, warm-started from `start`.
double resolve(const TrajectoryProblem& problem, const Trajectory& start) {
  PhaseCollocation nlp(problem);
  nlp.setInitialGuess(start);
  const SolverResult r = IpoptSolver(IpoptOptions{}).solve(nlp);
  EXPECT_EQ(r.status, SolverStatus::kSolveSucceeded) << r.message;
  return nlp.trajectory(r.z.data()).duration();
}

class BatSensitivity : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    base_ = new study::SolveReport(solveWith(bat_perch::makeProblem(), bat_perch::makeProblem().defaults, IpoptOptions{}));
  }
  static void TearDownTestSuite() { delete base_; }
  static study::SolveReport* base_;
};
study::SolveReport* BatSensitivity::base_ = nullptr;

// d t_f* / d(bound): the bound moved both ways, the bat's alpha staying at it.
double boundDifference(int j, bool upper, double delta, const Trajectory& start) {
  double tf[2];
  for (int side = 0; side < 2; ++side) {
    TrajectoryProblem p = bat_perch::makeProblem();
    (upper ? p.param_bounds.upper : p.param_bounds.lower)(j) += side ? delta : -delta;
    tf[side] = resolve(p, start);
  }
  return (tf[1] - tf[0]) / (2 * delta);
}

TEST_F(BatSensitivity, MassBoundsMatchReSolvesWithinFivePercent) {
  ASSERT_EQ(base_->solver.status, SolverStatus::kSolveSucceeded);
  const std::vector<ParameterSensitivity>& s = base_->sensitivities;
  const Trajectory& start = base_->trajectory;
  struct Case {
    const char* name;
    int index;
    const char* kind;
  };
  for (const Case& c : {Case{"alpha_fl", 0, "lower bound"}, Case{"alpha_t", 1, "upper bound"},
                        Case{"alpha_m", 2, "upper bound"}}) {
    const ParameterSensitivity& r = find(s, c.name);
    EXPECT_EQ(r.kind, c.kind) << c.name;
    const double fd = boundDifference(c.index, r.kind == "upper bound", 0.2 * kGram, start);
    // The thesis' signs: lighter wings and a heavier tail and shifter perch faster.
    EXPECT_NEAR(r.derivative, fd, 0.05 * std::abs(fd)) << c.name << ": reported " << r.derivative * kGram * 1e3
                                                       << " ms/g, re-solves " << fd * kGram * 1e3 << " ms/g";
    EXPECT_GT(std::abs(fd), 1.0) << c.name << " (s/kg): the bound matters";
    // The figures the README quotes, printed so that this test reproduces them.
    std::cout << "  " << c.name << " " << c.kind << ": reported " << r.derivative << ", re-solves " << fd << " s/kg\n";
  }
}

// d t_f* / d c for each model constant of Table A.1, by re-solves of plants built with c +- delta.
TEST_F(BatSensitivity, ModelConstantsMatchReSolvesWithinFivePercent) {
  ASSERT_EQ(base_->solver.status, SolverStatus::kSolveSucceeded);
  const TrajectoryProblem problem = bat_perch::makeProblem();
  const Eigen::VectorXd c = problem.plant->constantValues();
  const std::vector<std::string> names = problem.plant->constantNames();
  const double tf = base_->trajectory.duration();
  for (Eigen::Index j = 0; j < c.size(); ++j) {
    const ParameterSensitivity& r = find(base_->sensitivities, names[j]);
    EXPECT_EQ(r.kind, "model constant");
    EXPECT_EQ(r.value, c(j));
    const double delta = 0.01 * c(j);
    double resolved[2];
    for (int side = 0; side < 2; ++side) {
      Eigen::VectorXd moved = c;
      moved(j) += side ? delta : -delta;
      TrajectoryProblem p = problem;
      p.plant = problem.plant->withConstantValues(moved);
      resolved[side] = resolve(p, base_->trajectory);
    }
    const double fd = (resolved[1] - resolved[0]) / (2 * delta);
    // Within 5 %, or, for a constant that hardly matters, within 1e-5 t_f per unit of c
    // relative (gravity: a free body's rotation about its centre of mass ignores it).
    EXPECT_NEAR(r.derivative, fd, 0.05 * std::abs(fd) + 1e-5 * tf / c(j))
        << names[j] << ": reported " << r.derivative << ", re-solves " << fd << " s/" << r.unit;
    std::cout << "  " << names[j] << ": reported " << r.derivative << ", re-solves " << fd << " s/" << r.unit << "\n";
  }
}

// The augmented formulation (alpha a state at every knot) reports the same figures:
// its multipliers are summed over the copies.
TEST_F(BatSensitivity, AugmentedFormulationAgreesWithShared) {
  const TrajectoryProblem problem = bat_perch::makeProblem();
  CollocationOptions options = problem.defaults;
  options.formulation = ParamFormulation::kAugmented;
  const study::SolveReport augmented = solveWith(problem, options, IpoptOptions{});
  ASSERT_EQ(augmented.solver.status, SolverStatus::kSolveSucceeded) << augmented.solver.message;
  ASSERT_EQ(augmented.sensitivities.size(), base_->sensitivities.size());
  for (size_t i = 0; i < augmented.sensitivities.size(); ++i) {
    const ParameterSensitivity &a = augmented.sensitivities[i], &s = base_->sensitivities[i];
    EXPECT_EQ(a.name, s.name);
    EXPECT_EQ(a.kind, s.kind) << a.name;
    EXPECT_NEAR(a.derivative, s.derivative, 0.01 * std::abs(s.derivative) + 1e-6) << a.name;
  }
}

}  // namespace
}  // namespace coopt
