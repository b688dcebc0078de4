#include "coopt/ipopt_solver.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include <gtest/gtest.h>

namespace coopt {
namespace {

// minimize (z0 - 1)^2 + (z1 - 2)^2 subject to z0 + z1 = rhs: the optimum is
// z = (1, 2) - (3 - rhs)/2 (1, 1). A second copy of the row with another rhs makes it
// infeasible; poison makes every evaluation non-finite.
class Projection : public Nlp {
 public:
  explicit Projection(double rhs, double second_rhs = std::nan(""), bool poison = false)
      : rhs_(rhs), second_(second_rhs), poison_(poison) {}
  int numVariables() const override { return 2; }
  int numConstraints() const override { return std::isnan(second_) ? 1 : 2; }
  void variableBounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
    lo.setConstant(-std::numeric_limits<double>::infinity());
    hi.setConstant(std::numeric_limits<double>::infinity());
  }
  void constraintBounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
    lo(0) = hi(0) = rhs_;
    if (numConstraints() == 2) lo(1) = hi(1) = second_;
  }
  Eigen::VectorXd initialPoint() const override { return Eigen::Vector2d(5.0, -3.0); }
  const std::vector<int>& jacobianRows() const override { return rows_[numConstraints() - 1]; }
  const std::vector<int>& jacobianCols() const override { return cols_[numConstraints() - 1]; }
  bool objective(const double* z, double& f) override {
    f = (z[0] - 1) * (z[0] - 1) + (z[1] - 2) * (z[1] - 2);
    return !poison_;
  }
  bool objectiveGradient(const double* z, double* g) override {
    g[0] = 2 * (z[0] - 1);
    g[1] = 2 * (z[1] - 2);
    return !poison_;
  }
  bool constraints(const double* z, double* g) override {
    g[0] = z[0] + z[1];
    if (numConstraints() == 2) g[1] = z[0] + z[1];
    return !poison_;
  }
  bool jacobianValues(const double*, double* v) override {
    for (int i = 0; i < 2 * numConstraints(); ++i) v[i] = 1.0;
    return !poison_;
  }

 private:
  double rhs_, second_;
  bool poison_;
  std::vector<int> rows_[2] = {{0, 0}, {0, 0, 1, 1}};
  std::vector<int> cols_[2] = {{0, 1}, {0, 1, 0, 1}};
};

// The same with its exact Hessian of the Lagrangian, 2 I (the constraints are linear).
class ProjectionWithHessian final : public Projection {
 public:
  using Projection::Projection;
  bool hasHessian() const override { return true; }
  const std::vector<int>& hessianRows() const override { return diagonal_; }
  const std::vector<int>& hessianCols() const override { return diagonal_; }
  bool hessianValues(const double*, double sigma, const double*, double* v) override {
    v[0] = v[1] = 2.0 * sigma;
    return true;
  }

 private:
  std::vector<int> diagonal_ = {0, 1};
};

TEST(IpoptSolver, UsesTheExactHessianInOneNewtonStep) {
  ProjectionWithHessian nlp(1.0);
  IpoptOptions o;
  o.hessian_approximation = "exact";
  const SolverResult r = IpoptSolver(o).solve(nlp);
  ASSERT_TRUE(isSuccess(r.status)) << r.message;
  EXPECT_NEAR(r.z(0), 0.0, 1e-7);
  EXPECT_NEAR(r.z(1), 1.0, 1e-7);
  EXPECT_GT(r.hessian_evaluations, 0);
  EXPECT_EQ(r.hessian, "exact");
  // A quadratic with linear constraints: Newton's step is exact, so only the barrier's
  // iterations remain; L-BFGS needs more.
  o.hessian_approximation = "limited-memory";
  const SolverResult bfgs = IpoptSolver(o).solve(nlp);
  EXPECT_EQ(bfgs.hessian_evaluations, 0);
  EXPECT_EQ(bfgs.hessian, "limited-memory");
  // auto: exact when the NLP has one, else limited-memory.
  EXPECT_EQ(IpoptSolver().solve(nlp).hessian, "exact");
  Projection plain(1.0);
  EXPECT_EQ(IpoptSolver().solve(plain).hessian, "limited-memory");
  EXPECT_LE(r.iterations, bfgs.iterations);
}

TEST(IpoptSolver, SolvesAProjection) {
  Projection nlp(1.0);
  const SolverResult r = IpoptSolver().solve(nlp);
  ASSERT_EQ(r.status, SolverStatus::kSolveSucceeded) << r.message;
  EXPECT_TRUE(isSuccess(r.status));
  EXPECT_NEAR(r.z(0), 0.0, 1e-7);
  EXPECT_NEAR(r.z(1), 1.0, 1e-7);
  EXPECT_NEAR(r.objective, 2.0, 1e-7);
  EXPECT_GT(r.iterations, 0);
  EXPECT_GT(r.constraint_evaluations, 0);
  EXPECT_GT(r.jacobian_evaluations, 0);
  EXPECT_GE(r.wall_time, 0.0);
  EXPECT_EQ(statusName(r.status), "Solve_Succeeded");
}

// The projection with z_1 <= cap: at cap = 0.5 the bound is active, z = (0.5, 0.5).
class CappedProjection final : public Projection {
 public:
  explicit CappedProjection(double cap) : Projection(1.0), cap_(cap) {}
  void variableBounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
    Projection::variableBounds(lo, hi);
    hi(1) = cap_;
  }
  Eigen::VectorXd initialPoint() const override { return Eigen::Vector2d(0.0, cap_ - 1.0); }

 private:
  double cap_;
};

// The multipliers mean what ipopt_solver.h says: F*(cap, rhs) = (rhs - cap - 1)^2 + (cap - 2)^2,
// so dF*/dcap = -2 = -z_upper and dF*/drhs = -1 = -lambda; and re-solves agree.
TEST(IpoptSolver, ReturnsTheMultipliersAsSensitivities) {
  const SolverResult r = [] {
    CappedProjection nlp(0.5);
    return IpoptSolver().solve(nlp);
  }();
  ASSERT_TRUE(isSuccess(r.status)) << r.message;
  ASSERT_EQ(r.upper_bound_multipliers.size(), 2);
  ASSERT_EQ(r.lower_bound_multipliers.size(), 2);
  ASSERT_EQ(r.constraint_multipliers.size(), 1);
  EXPECT_NEAR(r.upper_bound_multipliers(1), 2.0, 1e-6);
  EXPECT_NEAR(r.upper_bound_multipliers(0), 0.0, 1e-6);
  EXPECT_NEAR(r.lower_bound_multipliers.cwiseAbs().maxCoeff(), 0.0, 1e-6);
  EXPECT_NEAR(r.constraint_multipliers(0), 1.0, 1e-6);
  const double delta = 1e-4;
  CappedProjection above(0.5 + delta), below(0.5 - delta);
  const double slope = (IpoptSolver().solve(above).objective - IpoptSolver().solve(below).objective) / (2 * delta);
  EXPECT_NEAR(slope, -r.upper_bound_multipliers(1), 1e-5);
}

// The capped projection with a row z0 + z1 = rhs of its own and a start of its own.
class CappedFrom final : public Projection {
 public:
  CappedFrom(double rhs, Eigen::Vector2d start) : Projection(rhs), start_(std::move(start)) {}
  void variableBounds(Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const override {
    Projection::variableBounds(lo, hi);
    hi(1) = 0.5;
  }
  Eigen::VectorXd initialPoint() const override { return start_; }

 private:
  Eigen::Vector2d start_;
};

// A start with multipliers that meets the constraints is taken as the NLP's own optimum and
// kept there; the optimum of rhs = 1 started at rhs = 1.5 misses its row by 0.5: a moved
// start, which ends at the closed form z = (rhs - 0.5, 0.5) all the same.
TEST(IpoptSolver, AStartThatMissesTheConstraintsIsAMovedStart) {
  CappedFrom first(1.0, {0.0, -0.5});
  const SolverResult r = IpoptSolver().solve(first);
  ASSERT_TRUE(isSuccess(r.status)) << r.message;
  EXPECT_EQ(r.dual_start, DualStart::kNone);
  const NlpMultipliers duals{r.constraint_multipliers, r.lower_bound_multipliers, r.upper_bound_multipliers};
  CappedFrom same(1.0, r.z);
  const SolverResult again = IpoptSolver().solve(same, {}, &duals);
  ASSERT_TRUE(isSuccess(again.status)) << again.message;
  EXPECT_EQ(again.dual_start, DualStart::kAtOptimum);
  EXPECT_LE(again.iterations, 1);
  EXPECT_NEAR((again.z - r.z).cwiseAbs().maxCoeff(), 0.0, 1e-8);
  CappedFrom moved(1.5, r.z);
  const SolverResult there = IpoptSolver().solve(moved, {}, &duals);
  ASSERT_TRUE(isSuccess(there.status)) << there.message;
  EXPECT_EQ(there.dual_start, DualStart::kMoved);
  EXPECT_NEAR(there.z(0), 1.0, 1e-6);
  EXPECT_NEAR(there.z(1), 0.5, 1e-6);
  // A violation up to warm_start.feasible still counts as the optimum's own.
  IpoptOptions lenient;
  lenient.warm_start.feasible = 1.0;
  EXPECT_EQ(IpoptSolver(lenient).solve(moved, {}, &duals).dual_start, DualStart::kAtOptimum);
}

TEST(IpoptSolver, RawOptionsAreTypedAndChecked) {
  Projection nlp(1.0);
  IpoptOptions o;
  o.raw = {{"mu_init", "0.5"}, {"max_iter", "50"}, {"mu_strategy", "adaptive"}};
  EXPECT_EQ(IpoptSolver(o).solve(nlp).status, SolverStatus::kSolveSucceeded);
  o.raw = {{"max_iter", "1"}};  // applied after the fields, so it wins over max_iterations
  EXPECT_EQ(IpoptSolver(o).solve(nlp).status, SolverStatus::kMaximumIterationsExceeded);
  for (const auto& bad : std::vector<std::pair<std::string, std::string>>{
           {"no_such_option", "1"}, {"max_iter", "many"}, {"mu_strategy", "sideways"}, {"tol", "-1"}}) {
    o.raw = {bad};
    const SolverResult r = IpoptSolver(o).solve(nlp);
    EXPECT_EQ(r.status, SolverStatus::kInvalidOption) << bad.first;
    EXPECT_NE(r.message.find(bad.first), std::string::npos) << r.message;
  }
}

TEST(IpoptSolver, ReportsFailuresAsStatuses) {
  IpoptOptions one;
  one.max_iterations = 1;
  Projection slow(1.0);
  const SolverResult r = IpoptSolver(one).solve(slow);
  EXPECT_EQ(r.status, SolverStatus::kMaximumIterationsExceeded);
  EXPECT_FALSE(isSuccess(r.status));
  EXPECT_FALSE(r.message.empty());

  Projection infeasible(1.0, 3.0);
  EXPECT_FALSE(isSuccess(IpoptSolver().solve(infeasible).status));
  Projection poisoned(1.0, std::nan(""), true);
  EXPECT_FALSE(isSuccess(IpoptSolver().solve(poisoned).status));
}

TEST(IpoptOptions, ValidationNamesTheField) {
  IpoptOptions o;
  o.tolerance = 0.0;
  EXPECT_THROW(IpoptSolver{o}, std::invalid_argument);
  o = IpoptOptions{};
  o.hessian_approximation = "newton";
  EXPECT_THROW(IpoptSolver{o}, std::invalid_argument);
  o = IpoptOptions{};
  o.hessian_approximation = "exact";  // valid, but the NLP must have a Hessian
  Projection no_hessian(1.0);
  const SolverResult r = IpoptSolver{o}.solve(no_hessian);
  EXPECT_EQ(r.status, SolverStatus::kInvalidOption);
  EXPECT_NE(r.message.find("has none"), std::string::npos) << r.message;
  o = IpoptOptions{};
  o.max_iterations = -1;
  EXPECT_THROW(IpoptSolver{o}, std::invalid_argument);
  o = IpoptOptions{};
  o.mumps_mem_percent = 0;  // Ipopt's doubling on a MUMPS shortage would never grow it
  EXPECT_THROW(IpoptSolver{o}, std::invalid_argument);
  o = IpoptOptions{};
  o.warm_start.feasible = -1.0;
  EXPECT_THROW(IpoptSolver{o}, std::invalid_argument);
  for (const double push : {0.0, 0.6, std::nan("")}) {  // Ipopt's pushes are in (0, 0.5]
    o = IpoptOptions{};
    o.warm_start.push = push;
    EXPECT_THROW(IpoptSolver{o}, std::invalid_argument) << push;
    o = IpoptOptions{};
    o.warm_start.moved_push = push;
    EXPECT_THROW(IpoptSolver{o}, std::invalid_argument) << push;
  }
  for (int order : {-1, 8}) {  // MUMPS's orderings are 0 to 7
    o = IpoptOptions{};
    o.mumps_pivot_order = order;
    EXPECT_THROW(IpoptSolver{o}, std::invalid_argument) << order;
  }
  o = IpoptOptions{};
  o.mumps_pivot_order = 0;  // AMD solves as well as MUMPS's own choice
  ProjectionWithHessian amd(1.0);
  EXPECT_TRUE(isSuccess(IpoptSolver{o}.solve(amd).status));
  EXPECT_EQ(parseRawOption("tol=1e-9"), std::make_pair(std::string("tol"), std::string("1e-9")));
  EXPECT_THROW(parseRawOption("tol"), std::invalid_argument);
  EXPECT_THROW(parseRawOption("=3"), std::invalid_argument);
  EXPECT_THROW(parseRawOption("tol="), std::invalid_argument);
}

}  // namespace
}  // namespace coopt
