// PhaseCollocation's sparsity patterns (core/src/phase_collocation_patterns.cpp) come from
// the plant's and costs' structure, not from values at a random point: a plant whose
// branch is switched off wherever a point within the bounds would be drawn keeps the
// entries that branch needs, and passes the derivative check where it is switched on.
// With the sampled patterns this replaced (one point within the bounds), the same check of
// the switched rail at q in [9.6, 9.9] failed: Jacobian error 0.947 at d(defect of qd,
// interval 0)/d(q at node 0), exact 0 against a difference of 0.947, and Hessian error 1.0 at
// d2L/d(qd at node 0)d(q at node 0), exact 0 against 0.533.
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bat_perch/bat_perch.h"
#include "coopt/autodiff_plant.h"
#include "coopt/cost.h"
#include "coopt/derivative_check.h"
#include "coopt/phase_collocation.h"
#include "coopt/trajectory.h"

namespace coopt {
namespace {

// q'' = q q' (a contact that engages near the end of the rail, q > 9.5) or u (free flight).
// A point drawn within q's bounds [0, 10] away from their ends, as sampling did, is in
// [1, 9]: the contact branch and its q, q' dependence are never seen there.
struct SwitchedRail {
  static constexpr int kStates = 2, kInputs = 1, kParams = 0;
  std::vector<std::string> stateNames() const { return {"q", "qd"}; }
  std::vector<std::string> inputNames() const { return {"u"}; }
  std::vector<std::string> paramNames() const { return {}; }
  template <typename T>
  void operator()(const T* x, const T* u, const T*, T* xdot) const {
    xdot[0] = x[1];
    xdot[1] = x[0] > 9.5 ? x[0] * x[1] : u[0];
  }
};

// The same switch written as a kink, q'' = max(q q', u): the tracer takes both sides, so
// the pattern stays sparse (no (u, u) or (q, q) second derivative).
struct KinkedRail : SwitchedRail {
  template <typename T>
  void operator()(const T* x, const T* u, const T*, T* xdot) const {
    xdot[0] = x[1];
    xdot[1] = fmax(x[0] * x[1], u[0]);
  }
};

TrajectoryProblem railProblem(std::shared_ptr<const Plant> plant) {
  TrajectoryProblem p;
  p.name = "switched_rail";
  p.plant = std::move(plant);
  p.state_bounds = Box{Eigen::Vector2d(0.0, -5.0), Eigen::Vector2d(10.0, 5.0)};
  p.input_bounds = Box{Eigen::VectorXd::Constant(1, -1.0), Eigen::VectorXd::Constant(1, 1.0)};
  p.param_bounds = Box{Eigen::VectorXd(0), Eigen::VectorXd(0)};
  p.min_duration = 0.5;
  p.max_duration = 2.0;
  p.initial = LinearKnotConstraint{Eigen::Matrix2d::Identity(), Eigen::Vector2d(0.0, 0.0)};
  p.final = LinearKnotConstraint{Eigen::RowVector2d(1.0, 0.0), Eigen::VectorXd::Constant(1, 1.0)};
  p.running_cost = std::make_shared<AutoDiffRunningCost<InputSquared<2, 1>>>();
  p.initial_guess = [](int knots) {
    return linearGuess(knots, 1.0, Eigen::Vector2d::Zero(), Eigen::Vector2d(1.0, 0.0), 1, Eigen::VectorXd(0));
  };
  p.defaults.knots = 5;
  // The trapezoid: with Simpson's rule the cost's Hermite midpoint brings f's full Hessian
  // into every block, which would hide the plant's own kink pattern.
  p.defaults.quadrature = CostQuadrature::kTrapezoid;
  return p;
}

// A point with every node's q in [q_lo, q_hi], qd and u in [-1, 1], and multipliers.
struct Point {
  Eigen::VectorXd z, lambda;
};
Point pointWith(PhaseCollocation& nlp, double q_lo, double q_hi, double u_lo, double u_hi, unsigned seed) {
  std::mt19937 rng(seed);
  const auto in = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  Point pt{Eigen::VectorXd(nlp.numVariables()), Eigen::VectorXd(nlp.numConstraints())};
  for (int n = 0; n < nlp.numNodes(); ++n) {
    pt.z(3 * n) = in(q_lo, q_hi);
    pt.z(3 * n + 1) = in(0.5, 1.0);
    pt.z(3 * n + 2) = in(u_lo, u_hi);
  }
  pt.z(nlp.numVariables() - 1) = 0.25;  // the step
  for (Eigen::Index r = 0; r < pt.lambda.size(); ++r) pt.lambda(r) = in(-1.0, 1.0);
  return pt;
}

std::string worst(const DerivativeCheck& check) {
  std::string out;
  for (const auto* list : {&check.worst_jacobian, &check.worst_hessian})
    for (const DerivativeError& e : *list)
      out += e.what + ": exact " + std::to_string(e.exact) + ", difference " + std::to_string(e.difference) + "\n";
  return out;
}

TEST(PhaseCollocationPatterns, BranchOnAStateFallsBackToDenseBlocks) {
  const AutoDiffPlant<SwitchedRail> plant;
  const DerivativePattern pattern = plant.dynamicsPattern();
  EXPECT_TRUE(pattern.jacobian.all());
  EXPECT_TRUE(pattern.hessian.all());
}

// The branch sampling missed (q > 9.5) and the one it saw: both pass, Jacobian and Hessian.
TEST(PhaseCollocationPatterns, SwitchedPlantPassesTheDerivativeCheckInBothBranches) {
  PhaseCollocation nlp(railProblem(std::make_shared<AutoDiffPlant<SwitchedRail>>()));
  for (const auto& [q_lo, q_hi] : {std::pair{9.6, 9.9}, std::pair{1.0, 9.0}}) {
    const Point pt = pointWith(nlp, q_lo, q_hi, -1.0, 1.0, 3);
    const DerivativeCheck check = checkDerivatives(nlp, pt.z, 1.0, pt.lambda);
    EXPECT_TRUE(check.passed()) << "q in [" << q_lo << ", " << q_hi << "]: jacobian " << check.jacobian_error
                                << ", hessian " << check.hessian_error << "\n" << worst(check);
  }
}

// max(q qd, u) on either side of its kink, with the sparse pattern the tracer proves.
TEST(PhaseCollocationPatterns, KinkIsTracedBothWays) {
  const AutoDiffPlant<KinkedRail> plant;
  const DerivativePattern pattern = plant.dynamicsPattern();
  DerivativePattern::Mask jacobian(2, 3), hessian(3, 3);
  jacobian << false, true, false, true, true, true;
  hessian << false, true, false, true, false, false, false, false, false;
  EXPECT_TRUE((pattern.jacobian == jacobian).all()) << pattern.jacobian;
  EXPECT_TRUE((pattern.hessian == hessian).all()) << pattern.hessian;

  PhaseCollocation nlp(railProblem(std::make_shared<AutoDiffPlant<KinkedRail>>()));
  PhaseCollocation dense(railProblem(std::make_shared<AutoDiffPlant<SwitchedRail>>()));
  EXPECT_LT(nlp.hessianRows().size(), dense.hessianRows().size());
  // q qd >= 1 > u, and q qd <= 0.5 < u.
  for (const auto& [q, u] : {std::pair{std::pair{2.0, 3.0}, std::pair{-1.0, 0.9}},
                             std::pair{std::pair{0.1, 0.5}, std::pair{0.6, 1.0}}}) {
    const Point pt = pointWith(nlp, q.first, q.second, u.first, u.second, 5);
    const DerivativeCheck check = checkDerivatives(nlp, pt.z, 1.0, pt.lambda);
    EXPECT_TRUE(check.passed()) << "q in [" << q.first << ", " << q.second << "]\n" << worst(check);
  }
}

// The bat at 81 knots (docs/performance.md): the structural patterns keep what sampling
// kept, no more (its trunk position enters no second derivative).
TEST(PhaseCollocationPatterns, BatPatternSizes) {
  CollocationOptions options = bat_perch::makeProblem().defaults;
  options.knots = 81;
  const PhaseCollocation nlp(bat_perch::makeProblem(), options);
  EXPECT_EQ(nlp.jacobianRows().size(), 25927u);
  EXPECT_EQ(nlp.hessianRows().size(), 18924u);
}

}  // namespace
}  // namespace coopt

namespace coopt {
namespace {

// Built WithoutHessian (for one Jacobian: the model constants' sensitivities), the NLP has
// the same Jacobian pattern and values as the whole one, and says it has no Hessian.
TEST(PhaseCollocationPatterns, WithoutTheHessianTheJacobianIsTheSame) {
  const TrajectoryProblem problem = bat_perch::makeProblem();
  PhaseCollocation whole(problem, problem.defaults);
  PhaseCollocation jacobian_only(problem, problem.defaults, PhaseCollocation::WithoutHessian{});
  EXPECT_TRUE(whole.hasHessian());
  EXPECT_FALSE(jacobian_only.hasHessian());
  EXPECT_TRUE(jacobian_only.hessianRows().empty());
  ASSERT_EQ(jacobian_only.jacobianRows(), whole.jacobianRows());
  ASSERT_EQ(jacobian_only.jacobianCols(), whole.jacobianCols());
  const Eigen::VectorXd z = whole.initialPoint();
  std::vector<double> a(whole.jacobianRows().size()), b(a.size());
  ASSERT_TRUE(whole.jacobianValues(z.data(), a.data()));
  ASSERT_TRUE(jacobian_only.jacobianValues(z.data(), b.data()));
  EXPECT_EQ(a, b);
  const Eigen::VectorXd lambda = Eigen::VectorXd::Ones(whole.numConstraints());
  std::vector<double> h(whole.hessianRows().size());
  EXPECT_FALSE(jacobian_only.hessianValues(z.data(), 1.0, lambda.data(), h.data()));
}

}  // namespace
}  // namespace coopt
