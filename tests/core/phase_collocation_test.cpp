#include "coopt/phase_collocation.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "bat_perch/bat_perch.h"
#include "core/nlp_checks.h"
#include "core/test_plants.h"

namespace coopt {
namespace {

struct Case {
  ParamFormulation formulation;
  TimeSteps steps;
  CostQuadrature quadrature;
  Transcription transcription = Transcription::kHermiteSimpson;
};

class CollocationJacobianTest : public ::testing::TestWithParam<Case> {};

TEST_P(CollocationJacobianTest, MatchesCentralDifferences) {
  CollocationOptions options;
  options.knots = 5;
  options.formulation = GetParam().formulation;
  options.time_steps = GetParam().steps;
  options.quadrature = GetParam().quadrature;
  options.transcription = GetParam().transcription;
  PhaseCollocation nlp(bat_perch::makeProblem(), options);
  for (unsigned seed : {1u, 2u, 3u}) {
    const Eigen::VectorXd z = testing::randomPointWithin(nlp, seed);
    testing::expectJacobianMatchesFiniteDifferences(nlp, z, "seed " + std::to_string(seed));
    testing::expectGradientMatchesFiniteDifferences(nlp, z, "seed " + std::to_string(seed));
    testing::expectHessianMatchesFiniteDifferences(nlp, z, seed, "seed " + std::to_string(seed));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Formulations, CollocationJacobianTest,
    ::testing::Values(Case{ParamFormulation::kShared, TimeSteps::kEqual, CostQuadrature::kTrapezoid},
                      Case{ParamFormulation::kAugmented, TimeSteps::kEqual, CostQuadrature::kTrapezoid},
                      Case{ParamFormulation::kShared, TimeSteps::kFree, CostQuadrature::kTrapezoid},
                      Case{ParamFormulation::kAugmented, TimeSteps::kFree, CostQuadrature::kCollocation},
                      Case{ParamFormulation::kShared, TimeSteps::kEqual, CostQuadrature::kCollocation},
                      Case{ParamFormulation::kShared, TimeSteps::kEqual, CostQuadrature::kCollocation,
                           Transcription::kTrapezoid},
                      Case{ParamFormulation::kAugmented, TimeSteps::kFree, CostQuadrature::kCollocation,
                           Transcription::kLobatto3},
                      Case{ParamFormulation::kShared, TimeSteps::kFree, CostQuadrature::kTrapezoid,
                           Transcription::kLobatto4},
                      Case{ParamFormulation::kShared, TimeSteps::kEqual, CostQuadrature::kCollocation,
                           Transcription::kLobatto5}));

// The bat's cost is l = 1, whose quadrature has no gradient; an input cost and a free
// mass exercise each transcription's cost rule (for hermite-simpson the chain through the
// midpoint and the knot Jacobians).
TEST(PhaseCollocation, InputCostGradientForEveryTranscription) {
  TrajectoryProblem problem = testing::minimumEnergy(0.7, 1.3);
  problem.param_bounds.upper(0) = 3.0;
  problem.max_step = 0.5;
  for (const std::string& name : transcriptionNames())
  for (ParamFormulation f : {ParamFormulation::kShared, ParamFormulation::kAugmented})
    for (TimeSteps s : {TimeSteps::kEqual, TimeSteps::kFree})
      for (CostQuadrature q : {CostQuadrature::kCollocation, CostQuadrature::kTrapezoid}) {
        CollocationOptions options;
        options.knots = 4;
        options.formulation = f;
        options.time_steps = s;
        options.quadrature = q;
        options.transcription = parseTranscription(name);
        PhaseCollocation nlp(problem, options);
        const std::string what = name + " " + toString(f) + " " + toString(s) + " " + toString(q);
        const Eigen::VectorXd z = testing::randomPointWithin(nlp, 7);
        testing::expectGradientMatchesFiniteDifferences(nlp, z, what);
        testing::expectJacobianMatchesFiniteDifferences(nlp, z, what);
        testing::expectHessianMatchesFiniteDifferences(nlp, z, 8, what);
      }
}

// A nonlinear final cost (no problem has one yet) and a running cost of the state: the
// Hessian's final-knot block and the cost's chain through the states.
struct CubicFinalCost {
  static constexpr int kStates = 2;
  template <typename T>
  T operator()(const T* x) const { return x[0] * x[0] * x[0] + x[0] * x[1] * x[1]; }
};
struct StateInputCost {
  static constexpr int kStates = 2, kInputs = 1;
  template <typename T>
  T operator()(const T* x, const T* u) const { return sin(x[0]) * u[0] * u[0] + x[1] * x[1] * x[0]; }
};

TEST(PhaseCollocation, HessianOfFinalAndStateCosts) {
  TrajectoryProblem problem = testing::restToRest(0.7);
  problem.param_bounds.upper(0) = 3.0;
  problem.final_cost = std::make_shared<AutoDiffFinalCost<CubicFinalCost>>();
  problem.running_cost = std::make_shared<AutoDiffRunningCost<StateInputCost>>();
  for (const std::string& name : transcriptionNames())
    for (ParamFormulation f : {ParamFormulation::kShared, ParamFormulation::kAugmented})
      for (CostQuadrature q : {CostQuadrature::kCollocation, CostQuadrature::kTrapezoid}) {
        CollocationOptions options;
        options.knots = 3;
        options.formulation = f;
        options.quadrature = q;
        options.transcription = parseTranscription(name);
        PhaseCollocation nlp(problem, options);
        const std::string what = name + " " + toString(f) + " " + toString(q);
        const Eigen::VectorXd z = testing::randomPointWithin(nlp, 9);
        testing::expectGradientMatchesFiniteDifferences(nlp, z, what);
        testing::expectHessianMatchesFiniteDifferences(nlp, z, 10, what);
      }
}

// Each node's Jet Jacobian once per point, shared by the intervals that touch it: 7 knots,
// and for lgl4 the 12 interior nodes of its 6 intervals too.
TEST(PhaseCollocation, EvaluatesEachNodeOncePerPoint) {
  for (const auto& [transcription, nodes] : {std::pair{Transcription::kHermiteSimpson, 7},
                                             std::pair{Transcription::kLobatto4, 19}}) {
    CollocationOptions options;
    options.knots = 7;
    options.transcription = transcription;
    PhaseCollocation nlp(bat_perch::makeProblem(), options);
    const Eigen::VectorXd z = nlp.initialPoint();
    std::vector<double> jac(nlp.jacobianRows().size());
    Eigen::VectorXd g(nlp.numConstraints()), grad(nlp.numVariables());
    double f = 0;
    ASSERT_TRUE(nlp.jacobianValues(z.data(), jac.data()));
    ASSERT_TRUE(nlp.objectiveGradient(z.data(), grad.data()));
    ASSERT_TRUE(nlp.constraints(z.data(), g.data()));
    ASSERT_TRUE(nlp.objective(z.data(), f));
    EXPECT_EQ(nlp.nodeJacobianEvaluations(), nodes) << toString(transcription);
    Eigen::VectorXd z2 = z;
    z2(0) += 1e-3;
    ASSERT_TRUE(nlp.jacobianValues(z2.data(), jac.data()));
    EXPECT_EQ(nlp.nodeJacobianEvaluations(), 2 * nodes) << toString(transcription);
  }
}

TEST(PhaseCollocation, SizesFollowTheFormulation) {
  CollocationOptions options;
  options.knots = 11;
  PhaseCollocation shared(bat_perch::makeProblem(), options);
  EXPECT_EQ(shared.numVariables(), 11 * 15 + 3 + 1);
  EXPECT_EQ(shared.numConstraints(), 10 * 12 + 2 + 5);
  options.formulation = ParamFormulation::kAugmented;
  options.time_steps = TimeSteps::kFree;
  PhaseCollocation augmented(bat_perch::makeProblem(), options);
  EXPECT_EQ(augmented.numVariables(), 11 * 18 + 10);
  EXPECT_EQ(augmented.numConstraints(), 10 * 15 + 2 + 5 + 1);
  // Four Lobatto nodes: two interior nodes per interval, three defect blocks.
  options = CollocationOptions{11};
  options.transcription = Transcription::kLobatto4;
  PhaseCollocation lgl4(bat_perch::makeProblem(), options);
  EXPECT_EQ(lgl4.numNodes(), 31);
  EXPECT_EQ(lgl4.numVariables(), 31 * 15 + 3 + 1);
  EXPECT_EQ(lgl4.numConstraints(), 10 * 3 * 12 + 2 + 5);
}

TEST(PhaseCollocation, PackAndTrajectoryRoundTrip) {
  CollocationOptions options;
  options.knots = 9;
  options.formulation = ParamFormulation::kAugmented;
  const TrajectoryProblem problem = bat_perch::makeProblem();
  PhaseCollocation nlp(problem, options);
  const Trajectory guess = problem.initial_guess(9);
  const Eigen::VectorXd z = nlp.pack(guess);
  const Trajectory back = nlp.trajectory(z.data());
  EXPECT_NEAR((back.x - guess.x).norm(), 0.0, 1e-15);
  EXPECT_NEAR((back.p - guess.p).norm(), 0.0, 1e-15);
  EXPECT_NEAR((back.t - guess.t).norm(), 0.0, 1e-15);
}

// With interior nodes the guess is resampled onto them: the knots keep their values and
// the nodes between lie on the guess's straight lines, at the Lobatto node times.
TEST(PhaseCollocation, ResamplesTheGuessOntoInteriorNodes) {
  CollocationOptions options{5};
  options.transcription = Transcription::kLobatto5;
  const TrajectoryProblem problem = bat_perch::makeProblem();
  PhaseCollocation nlp(problem, options);
  const Trajectory guess = problem.initial_guess(5);
  const Eigen::VectorXd z = nlp.initialPoint();
  const Trajectory nodes = nlp.trajectory(z.data());
  ASSERT_EQ(nodes.numKnots(), 17);
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR((nodes.x.row(4 * k) - guess.x.row(k)).norm(), 0.0, 1e-14) << k;
    EXPECT_NEAR(nodes.t(4 * k), guess.t(k), 1e-15) << k;
  }
  const double h = guess.t(1) - guess.t(0), tau = 0.5 - 0.5 * std::sqrt(3.0 / 7.0);
  EXPECT_NEAR(nodes.t(5), guess.t(1) + tau * h, 1e-15);
  EXPECT_NEAR((nodes.x.row(5) - ((1 - tau) * guess.x.row(1) + tau * guess.x.row(2))).norm(), 0.0, 1e-14);
}

TEST(PhaseCollocation, RejectsBadInputByName) {
  TrajectoryProblem problem = bat_perch::makeProblem();
  problem.state_bounds.lower(3) = 2.0;  // q_fl lower above its upper bound pi/2
  try {
    PhaseCollocation nlp(problem, CollocationOptions{});
    FAIL() << "inconsistent bounds accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("q_fl"), std::string::npos) << e.what();
  }
  CollocationOptions one_knot;
  one_knot.knots = 1;
  EXPECT_THROW(PhaseCollocation(bat_perch::makeProblem(), one_knot), std::invalid_argument);
  TrajectoryProblem short_bc = bat_perch::makeProblem();
  short_bc.final.b.resize(4);
  EXPECT_THROW(PhaseCollocation(short_bc, CollocationOptions{}), std::invalid_argument);
}

// A plant that divides by q: a guess at q = 0 is not finite, and evaluation says so.
struct Singular {
  static constexpr int kStates = 1, kInputs = 1, kParams = 0;
  std::vector<std::string> stateNames() const { return {"q"}; }
  std::vector<std::string> inputNames() const { return {"u"}; }
  std::vector<std::string> paramNames() const { return {}; }
  template <typename T>
  void operator()(const T* x, const T* u, const T*, T* xdot) const { xdot[0] = u[0] / x[0]; }
};

TEST(PhaseCollocation, ReportsNonFiniteDynamics) {
  TrajectoryProblem p;
  p.name = "singular";
  p.plant = std::make_shared<AutoDiffPlant<Singular>>();
  p.state_bounds = Box{Eigen::VectorXd::Constant(1, -1), Eigen::VectorXd::Constant(1, 1)};
  p.input_bounds = p.state_bounds;
  p.param_bounds = Box{Eigen::VectorXd(0), Eigen::VectorXd(0)};
  p.initial_guess = [](int k) {
    Trajectory g;
    g.t = Eigen::VectorXd::LinSpaced(k, 0, 1);
    g.x.setZero(k, 1);
    g.u.setOnes(k, 1);
    g.p.resize(0);
    return g;
  };
  PhaseCollocation nlp(p, CollocationOptions{});
  const Eigen::VectorXd z = nlp.initialPoint();
  Eigen::VectorXd g(nlp.numConstraints());
  std::vector<double> jac(nlp.jacobianRows().size());
  EXPECT_FALSE(nlp.constraints(z.data(), g.data()));
  EXPECT_FALSE(nlp.jacobianValues(z.data(), jac.data()));
  // Where: the guess has q = 0 at every knot, so the first is f(q) at node 0.
  EXPECT_EQ(nlp.firstNonFinite(z.data()), "f(q) at node 0 (t = 0 s)");
  Eigen::VectorXd z2 = z;
  for (int k = 0; k < 21; ++k) z2(2 * k) = 0.5;  // q away from 0 ...
  z2(2 * 7 + 1) = std::nan("");                   // ... but u at knot 7 is NaN
  EXPECT_EQ(nlp.firstNonFinite(z2.data()).substr(0, 13), "u at node 7 (");
}

// A failed solve names what is violated in the problem's terms.
TEST(PhaseCollocation, NamesItsRowsAndVariables) {
  CollocationOptions options;
  options.knots = 5;
  options.transcription = Transcription::kLobatto3;
  PhaseCollocation nlp(bat_perch::makeProblem(), options);
  const Eigen::VectorXd z = nlp.initialPoint();
  EXPECT_EQ(nlp.constraintLabel(0, z.data()).substr(0, 27), "defect of q_y, interval 0 (");
  EXPECT_NE(nlp.constraintLabel(12 + 5, z.data()).find("node 2 of 2"), std::string::npos);
  EXPECT_EQ(nlp.constraintLabel(4 * 24, z.data()), "initial condition q_y = -1.0472");
  EXPECT_EQ(nlp.constraintLabel(4 * 24 + 2, z.data()), "final condition q_y = -3.14159");
  EXPECT_EQ(nlp.variableLabel(12, z.data()).substr(0, 18), "u_fl at node 0 (t ");
  EXPECT_EQ(nlp.variableLabel(9 * 15, z.data()), "alpha_fl");
  EXPECT_EQ(nlp.variableLabel(nlp.numVariables() - 1, z.data()), "step h");
}

}  // namespace
}  // namespace coopt
