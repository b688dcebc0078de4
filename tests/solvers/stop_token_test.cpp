#include "coopt/stop_token.h"

#include <cmath>
#include <limits>
#include <thread>

#include <gtest/gtest.h>

#include "coopt/ipopt_solver.h"

namespace coopt {
namespace {

// Rosenbrock's valley from (-1.2, 1), unconstrained: dozens of L-BFGS iterations, so a stop
// requested part way is seen well before convergence. After `stop_after` gradients (one per
// iteration) it requests a stop on its token, as a signal handler would mid-solve.
class Rosenbrock final : public Nlp {
 public:
  Rosenbrock(StopToken stop, int stop_after) : stop_(std::move(stop)), stop_after_(stop_after) {}
  int numVariables() const override { return 2; }
  int numConstraints() const override { return 0; }
  void variableBounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
    lo.setConstant(-std::numeric_limits<double>::infinity());
    hi.setConstant(std::numeric_limits<double>::infinity());
  }
  void constraintBounds(Eigen::Ref<Eigen::VectorXd>, Eigen::Ref<Eigen::VectorXd>) const override {}
  Eigen::VectorXd initialPoint() const override { return Eigen::Vector2d(-1.2, 1.0); }
  const std::vector<int>& jacobianRows() const override { return none_; }
  const std::vector<int>& jacobianCols() const override { return none_; }
  bool objective(const double* z, double& f) override {
    f = value(z);
    return true;
  }
  bool objectiveGradient(const double* z, double* g) override {
    g[0] = -2 * (1 - z[0]) - 400 * z[0] * (z[1] - z[0] * z[0]);
    g[1] = 200 * (z[1] - z[0] * z[0]);
    if (++gradients_ == stop_after_) stop_.requestStop();
    return true;
  }
  bool constraints(const double*, double*) override { return true; }
  bool jacobianValues(const double*, double*) override { return true; }

  static double value(const double* z) { return (1 - z[0]) * (1 - z[0]) + 100 * std::pow(z[1] - z[0] * z[0], 2); }

 private:
  StopToken stop_;
  int stop_after_;
  int gradients_ = 0;
  std::vector<int> none_;
};

TEST(StopToken, CopiesShareOneFlagAndTheDefaultNeverStops) {
  const StopToken never;
  never.requestStop();
  EXPECT_FALSE(never.stopRequested());
  EXPECT_EQ(never.flag(), nullptr);
  const StopToken token = StopToken::create();
  const StopToken copy = token;
  EXPECT_FALSE(copy.stopRequested());
  std::thread([token] { token.requestStop(); }).join();  // from another thread
  EXPECT_TRUE(copy.stopRequested());
  EXPECT_EQ(copy.flag(), token.flag());
}

TEST(StopToken, AnUnrequestedTokenLetsTheSolveConverge) {
  Rosenbrock nlp(StopToken::create(), -1);
  const SolverResult r = IpoptSolver().solve(nlp, StopToken::create());
  ASSERT_EQ(r.status, SolverStatus::kSolveSucceeded) << r.message;
  EXPECT_GT(r.iterations, 15);
  EXPECT_NEAR(r.z(0), 1.0, 1e-6);
}

// Requested before the solve: Ipopt stops after iteration 0, at the starting point.
TEST(StopToken, ARequestFromTheStartStopsAtTheFirstIterate) {
  const StopToken stop = StopToken::create();
  stop.requestStop();
  Rosenbrock nlp(StopToken(), -1);
  const SolverResult r = IpoptSolver().solve(nlp, stop);
  EXPECT_EQ(r.status, SolverStatus::kInterrupted);
  EXPECT_FALSE(isSuccess(r.status));
  EXPECT_EQ(r.iterations, 0);
  ASSERT_EQ(r.z.size(), 2);
  EXPECT_EQ(r.z(0), -1.2);
  EXPECT_EQ(r.z(1), 1.0);
  EXPECT_EQ(statusName(r.status), "Interrupted");
  EXPECT_EQ(statusFromName("Interrupted"), SolverStatus::kInterrupted);
}

// Requested during iteration k: the solve ends there with that iterate, far from the optimum.
TEST(StopToken, ARequestMidSolveStopsAtTheNextIteration) {
  const StopToken stop = StopToken::create();
  constexpr int kGradients = 6;
  Rosenbrock nlp(stop, kGradients);
  const SolverResult r = IpoptSolver().solve(nlp, stop);
  EXPECT_EQ(r.status, SolverStatus::kInterrupted) << r.message;
  EXPECT_GE(r.iterations, kGradients - 2);
  EXPECT_LE(r.iterations, kGradients);
  ASSERT_EQ(r.z.size(), 2);
  ASSERT_TRUE(r.z.allFinite());
  EXPECT_DOUBLE_EQ(r.objective, Rosenbrock::value(r.z.data()));  // the iterate's own F
  EXPECT_GT(std::abs(r.z(0) - 1.0), 1e-3);
}

}  // namespace
}  // namespace coopt
