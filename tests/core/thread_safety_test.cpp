// One problem evaluated from several threads at once gives, bit for bit, what one thread
// gives: plants and costs hold no mutable workspace. Checked on the augmented form of every
// built-in problem (the adapters that used to keep scratch), whose Jacobian and Hessian are
// also checked against the base plant's, entry by entry.
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "builtin_problems.h"
#include "coopt/augmented_problem.h"

namespace coopt {
namespace {

// Everything one evaluation point gives: dynamics, Jacobian, weighted Hessian, and the
// running cost's value, gradient and Hessian.
struct Evaluation {
  Eigen::VectorXd ydot, cost_gradient;
  Eigen::MatrixXd jacobian, hessian, cost_hessian;
  double cost = 0.0;
  bool operator==(const Evaluation& o) const {
    return ydot == o.ydot && jacobian == o.jacobian && hessian == o.hessian && cost == o.cost &&
           cost_gradient == o.cost_gradient && cost_hessian == o.cost_hessian;
  }
};

struct Point {
  Eigen::VectorXd y, u, weights;
};

std::vector<Point> points(const TrajectoryProblem& aug, int count) {
  std::srand(7);
  const Plant& plant = *aug.plant;
  std::vector<Point> out;
  for (int k = 0; k < count; ++k) {
    const Trajectory guess = aug.initial_guess(5);
    Point p;
    // The guess's state with the design appended, moved a little: a point the model can evaluate.
    p.y.resize(plant.numStates());
    p.y << guess.x.row(2).transpose(), guess.p;
    p.y += 1e-2 * Eigen::VectorXd::Random(p.y.size()).cwiseProduct(p.y.cwiseAbs() + Eigen::VectorXd::Ones(p.y.size()));
    p.u = guess.u.row(2).transpose() + 1e-2 * Eigen::VectorXd::Random(plant.numInputs());
    p.weights = Eigen::VectorXd::Random(plant.numStates());
    out.push_back(p);
  }
  return out;
}

Evaluation evaluate(const TrajectoryProblem& aug, const Point& p) {
  const Plant& plant = *aug.plant;
  const int n = plant.jacobianCols();
  Evaluation e;
  e.ydot.resize(plant.numStates());
  e.jacobian.setConstant(plant.numStates(), n, 7.0);  // garbage in: every entry must be written
  e.hessian.setConstant(n, n, 7.0);
  plant.dynamicsJacobian(p.y.data(), p.u.data(), nullptr, e.ydot.data(), e.jacobian);
  plant.dynamicsHessian(p.y.data(), p.u.data(), nullptr, p.weights.data(), e.hessian);
  if (aug.running_cost) {
    const int m = plant.numStates() + plant.numInputs();
    e.cost_gradient.setConstant(m, 7.0);
    e.cost_hessian.setConstant(m, m, 7.0);
    e.cost = aug.running_cost->gradient(p.y.data(), p.u.data(), e.cost_gradient);
    aug.running_cost->hessian(p.y.data(), p.u.data(), e.cost_hessian);
  }
  return e;
}

class ThreadSafety : public ::testing::TestWithParam<std::string> {};

TEST_P(ThreadSafety, AugmentedPlantAndCostsGiveTheSameBitsFromEveryThread) {
  const TrajectoryProblem base = builtinProblems().find(GetParam())->make();
  const TrajectoryProblem aug = augmentProblem(base);
  const std::vector<Point> at = points(aug, 6);
  std::vector<Evaluation> single;
  for (const Point& p : at) single.push_back(evaluate(aug, p));

  constexpr int kThreads = 4, kRounds = 20;
  std::vector<std::vector<Evaluation>> seen(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (int r = 0; r < kRounds; ++r)
        for (size_t k = 0; k < at.size(); ++k) seen[t].push_back(evaluate(aug, at[(k + t + r) % at.size()]));
    });
  for (std::thread& t : threads) t.join();
  for (int t = 0; t < kThreads; ++t)
    for (int r = 0; r < kRounds; ++r)
      for (size_t k = 0; k < at.size(); ++k)
        ASSERT_TRUE(seen[t][r * at.size() + k] == single[(k + t + r) % at.size()]) << "thread " << t << ", round " << r;

  // The augmented derivatives are the base plant's with [x | u | alpha] reordered to
  // [x alpha | u], and zero rows for alpha' = 0.
  const Plant& plant = *base.plant;
  const int nx = plant.numStates(), nu = plant.numInputs(), np = plant.numParams(), n = nx + nu + np;
  const Point& p = at.front();
  Eigen::VectorXd xdot(nx);
  Eigen::MatrixXd jacobian(nx, n), hessian(n, n);
  plant.dynamicsJacobian(p.y.data(), p.u.data(), p.y.data() + nx, xdot.data(), jacobian);
  plant.dynamicsHessian(p.y.data(), p.u.data(), p.y.data() + nx, p.weights.data(), hessian);
  std::vector<int> column_of(n);  // the augmented column of each base column
  for (int i = 0; i < nx; ++i) column_of[i] = i;
  for (int i = 0; i < nu; ++i) column_of[nx + i] = nx + np + i;
  for (int i = 0; i < np; ++i) column_of[nx + nu + i] = nx + i;
  const Evaluation& e = single.front();
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < nx; ++i) EXPECT_EQ(e.jacobian(i, column_of[j]), jacobian(i, j)) << i << ", " << j;
    for (int i = 0; i < np; ++i) EXPECT_EQ(e.jacobian(nx + i, column_of[j]), 0.0);
    for (int i = 0; i < n; ++i) EXPECT_EQ(e.hessian(column_of[i], column_of[j]), hessian(i, j)) << i << ", " << j;
  }
}

INSTANTIATE_TEST_SUITE_P(Builtin, ThreadSafety, ::testing::Values("acrobot", "bat_perch", "brachistochrone", "cart_pole",
                                                                    "mass_rail"));

}  // namespace
}  // namespace coopt
