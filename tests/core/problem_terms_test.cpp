// The problem language (coopt/problem_terms.h): each kind of term's exact derivatives through
// the collocation, in every transcription, formulation and time-step mode, against finite
// differences; and small problems whose optima are known in closed form, posed with the terms.
#include "coopt/problem_terms.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/nlp_checks.h"
#include "core/test_plants.h"
#include "coopt/phase_collocation.h"
#include "study/solve_with.h"

namespace coopt {
namespace {

// Functors over the mass on a rail: x = [q, v], u = [force], p = [mass]. Deliberately
// nonlinear in everything they read, time included.
struct CurvedPath {
  static constexpr int kStates = 2, kInputs = 1, kParams = 1, kOutputs = 2;
  template <typename T>
  void operator()(const T* x, const T* u, const T* p, const T& t, T* g) const {
    g[0] = x[1] * x[1] + p[0] * u[0] * t;
    g[1] = sin(x[0]) * t * t;
  }
};
struct CurvedBoundary {
  static constexpr int kStates = 2, kParams = 1, kOutputs = 1;
  template <typename T>
  void operator()(const T* x0, const T* xN, const T* p, const T& tf, T* psi) const {
    psi[0] = x0[1] * xN[0] + sin(p[0]) + tf * tf * xN[1];
  }
};
struct MassSquared {
  static constexpr int kParams = 1, kOutputs = 1;
  template <typename T>
  void operator()(const T* p, T* c) const {
    c[0] = p[0] * p[0];
  }
};
struct TimeTimesMass {
  static constexpr int kStates = 2, kParams = 1;
  template <typename T>
  T operator()(const T*, const T* xN, const T* p, const T& tf) const {
    return tf * p[0] + xN[0] * xN[0];
  }
};
struct TimedEffort {  // reads t: the problem gains a clock state
  static constexpr int kStates = 2, kInputs = 1, kParams = 1;
  template <typename T>
  T operator()(const T* x, const T* u, const T* p, const T& t) const {
    return u[0] * u[0] * p[0] + x[0] * t;
  }
};
struct ForceSquared {
  static constexpr int kStates = 2, kInputs = 1, kParams = 1;
  template <typename T>
  T operator()(const T*, const T* u, const T*, const T&) const {
    return u[0] * u[0];
  }
};
struct InverseMass {
  static constexpr int kStates = 2, kParams = 1;
  template <typename T>
  T operator()(const T*, const T*, const T* p, const T&) const {
    return 1.0 / p[0];
  }
};
struct Position {
  static constexpr int kStates = 1, kInputs = 1, kParams = 1, kOutputs = 1;
  template <typename T>
  void operator()(const T* x, const T*, const T*, const T&, T* g) const {
    g[0] = x[0];
  }
};

struct Bowl {  // no t: may be enforced at the Hermite-Simpson midpoints
  static constexpr int kStates = 2, kInputs = 1, kParams = 1, kOutputs = 2;
  template <typename T>
  void operator()(const T* x, const T* u, const T* p, const T&, T* g) const {
    g[0] = x[1] * x[1] * p[0] + sin(x[0]) * u[0];
    g[1] = x[0] * u[0] * u[0];
  }
};

struct ThreeStates {  // one state more than the rail has
  static constexpr int kStates = 3, kInputs = 1, kParams = 1, kOutputs = 1;
  template <typename T>
  void operator()(const T* x, const T*, const T*, const T&, T* g) const {
    g[0] = x[2];
  }
};

TrajectoryProblem everyKindOfTerm() {
  TrajectoryProblem p = testing::minimumTime(1.0, 0.5, 2.0);
  addPathConstraint(p, "curved", CurvedPath{}, -10.0, 10.0);
  addPathConstraint(p, "bowl", Bowl{}, -20.0, 20.0);
  p.path_constraints.back().at_midpoints = true;
  addBoundaryConstraint(p, "curved_end", CurvedBoundary{}, -10.0, 10.0);
  addDesignConstraint(p, "mass_squared", MassSquared{}, 0.0, 9.0, "kg^2");
  addMayerCost(p, "time_mass", TimeTimesMass{}, 0.7);
  addIntegralConstraint(p, "timed_effort", TimedEffort{}, -kInf, 50.0);
  addRunningCost(p, "effort", ForceSquared{}, 0.3);
  addPeriodicity(p, "periodic_effort", {2});
  addBoundaryStateBounds(p, "final_speed", true, 1, -0.5, 0.5);
  return p;
}

TEST(ProblemTerms, AddsStatesForIntegralsAndAClockForTime) {
  const TrajectoryProblem p = everyKindOfTerm();
  EXPECT_EQ(p.plant->stateNames(), (std::vector<std::string>{"q", "v", "timed_effort", "t", "effort"}));
  EXPECT_EQ(p.clock_state, 3);
  EXPECT_EQ(p.initial.rows(), 2 + 3);  // q, v, then e(0) = 0 and t(0) = 0 and e(0) = 0
  EXPECT_NO_THROW(validate(p));
  const Trajectory guess = p.initial_guess(11);
  EXPECT_EQ(guess.x.cols(), 5);
  EXPECT_DOUBLE_EQ(guess.x(10, 3), guess.t(10));  // the clock's guess is the time
}

TEST(ProblemTerms, RejectsTermsThatDoNotFitByName) {
  TrajectoryProblem p = testing::minimumTime(1.0);
  EXPECT_THROW(addPathConstraint(p, "bad", CurvedPath{}, 1.0, 0.0), std::invalid_argument);
  addDesignConstraint(p, "twice", MassSquared{}, 0.0, 1.0);
  try {
    addDesignConstraint(p, "twice", MassSquared{}, 0.0, 1.0);
    FAIL() << "a repeated name was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'twice'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(addPathConstraint(p, "wide", ThreeStates{}, 0.0, 1.0), std::invalid_argument);
}

// Jacobian, gradient and Hessian of the whole NLP against central differences, with every
// kind of term, in every transcription, both formulations and both step modes.
TEST(ProblemTerms, DerivativesMatchFiniteDifferencesEverywhere) {
  TrajectoryProblem p = everyKindOfTerm();
  p.min_step = 0.1;  // random steps near 0 would make the differences, not the derivatives, wrong
  unsigned seed = 1;
  for (const std::string& name : transcriptionNames())
    for (const ParamFormulation f : {ParamFormulation::kShared, ParamFormulation::kAugmented})
      for (const TimeSteps steps : {TimeSteps::kEqual, TimeSteps::kFree}) {
        CollocationOptions options{4};
        options.transcription = parseTranscription(name);
        options.formulation = f;
        options.time_steps = steps;
        for (const bool bound_midpoints : {false, true})
          for (const bool meshed : {false, true}) {
          if (bound_midpoints && options.transcription != Transcription::kHermiteSimpson) continue;
          options.bound_midpoints = bound_midpoints;
          options.mesh = meshed ? std::vector<double>{0.0, 0.2, 0.45, 1.0} : std::vector<double>{};
          PhaseCollocation nlp(p, options);
          const std::string what = name + "/" + toString(f) + "/" + toString(steps) +
                                   (bound_midpoints ? "/bounded midpoints" : "") + (meshed ? "/a mesh" : "");
          const Eigen::VectorXd z = testing::randomPointWithin(nlp, ++seed);
          testing::expectJacobianMatchesFiniteDifferences(nlp, z, what);
          testing::expectGradientMatchesFiniteDifferences(nlp, z, what);
          testing::expectHessianMatchesFiniteDifferences(nlp, z, seed, what);
        }
      }
}

TEST(ProblemTerms, RowsAreNamedWithTheirNode) {
  const TrajectoryProblem p = everyKindOfTerm();
  PhaseCollocation nlp(p, CollocationOptions{5});
  const Eigen::VectorXd z = nlp.initialPoint();
  EXPECT_EQ(nlp.constraintLabel(nlp.firstTermRow(), z.data()).substr(0, 47),
            "path constraint curved[0] at node 0 (t = 0 s) w");
  const int last_boundary = nlp.numConstraints() - 2;  // the design constraint is last
  EXPECT_EQ(nlp.constraintLabel(last_boundary, z.data()).substr(0, 39), "boundary constraint final_speed within ");
  EXPECT_EQ(nlp.termRow(last_boundary).constraint->name, "final_speed");
  EXPECT_EQ(nlp.constraintLabel(last_boundary - 2, z.data()).substr(0, 33), "integral constraint timed_effort ");
}

// Bryson and Denham with q <= l as a path constraint instead of a state bound: the same
// closed-form optimum 8 / (9 l) (test_plants.h), at a knot on the touch point.
TEST(ProblemTerms, PathConstraintGivesBrysonDenhamsOptimum) {
  const double l = 1.0 / 6.0;
  TrajectoryProblem p = testing::brysonDenham(l);
  p.state_bounds.upper(0) = kInf;
  addPathConstraint(p, "ceiling", Position{}, -kInf, l, "m");
  CollocationOptions options{41};
  options.quadrature = CostQuadrature::kCollocation;
  const study::SolveReport r = solveWith(p, options);
  ASSERT_TRUE(r.solver.converged()) << r.solver.message;
  EXPECT_NEAR(r.solver.objective, 8.0 / (9.0 * l), 1e-6);
  EXPECT_LE(r.trajectory.x.col(0).maxCoeff(), l + 1e-8);
}

// The same at an even knot count with compressed Hermite-Simpson: no knot at t = 1/2, the
// cubic between the middle knots rises through the ceiling, and the sampled check of the
// path constraint (coopt/bound_check.h) names it; lgl3 puts a node at the midpoint and keeps it.
TEST(ProblemTerms, SampledCheckFindsAPathConstraintCrossedBetweenKnots) {
  const double l = 1.0 / 6.0;
  TrajectoryProblem p = testing::brysonDenham(l);
  p.state_bounds.upper(0) = kInf;
  addPathConstraint(p, "ceiling", Position{}, -kInf, l, "m");
  CollocationOptions options{40};
  const study::SolveReport hs = solveWith(p, options);
  ASSERT_TRUE(hs.solver.converged()) << hs.solver.message;
  EXPECT_EQ(hs.bounds.collocation.what, "path constraint ceiling at t = 0.5 s");
  EXPECT_GT(hs.bounds.collocation.relative, 1e-6);
  EXPECT_FALSE(hs.verified);
  options.transcription = Transcription::kLobatto3;
  const study::SolveReport lgl3 = solveWith(p, options);
  ASSERT_TRUE(lgl3.solver.converged()) << lgl3.solver.message;
  EXPECT_LT(lgl3.bounds.collocation.relative, 1e-6) << lgl3.bounds.collocation.what;
  EXPECT_NEAR(lgl3.solver.objective, 8.0 / (9.0 * l), 1e-4);
}

// The same 40 knots with the ceiling also at each midpoint (PathConstraint::at_midpoints):
// the middle interval's midpoint is t = 1/2, where q touches, so the cubic keeps below it and
// the cost comes back to 16/3 from above.
TEST(ProblemTerms, PathConstraintAtTheMidpointsKeepsTheCubicBelow) {
  const double l = 1.0 / 6.0;
  TrajectoryProblem p = testing::brysonDenham(l);
  p.state_bounds.upper(0) = kInf;
  addPathConstraint(p, "ceiling", Position{}, -kInf, l, "m");
  p.path_constraints.back().at_midpoints = true;
  const study::SolveReport r = solveWith(p, CollocationOptions{40});
  ASSERT_TRUE(r.solver.converged()) << r.solver.message;
  EXPECT_GT(r.solver.objective, 8.0 / (9.0 * l) - 1e-7);
  EXPECT_NEAR(r.solver.objective, 8.0 / (9.0 * l), 1e-4);
  EXPECT_LT(r.bounds.collocation.relative, 1e-6) << r.bounds.collocation.what;
  EXPECT_TRUE(r.verified);
  PhaseCollocation nlp(p, CollocationOptions{40});
  const Eigen::VectorXd z = nlp.initialPoint();
  const std::string label = nlp.constraintLabel(nlp.midpointConstraintRow(19, 0), z.data());
  EXPECT_EQ(label.rfind("path constraint ceiling at the midpoint of interval 19 (t = ", 0), 0u) << label;
}

TEST(ProblemTerms, AMidpointConstraintMayNotReadTime) {
  TrajectoryProblem p = testing::minimumTime(1.0);
  addPathConstraint(p, "curved", CurvedPath{}, -10.0, 10.0);
  p.path_constraints.back().at_midpoints = true;
  EXPECT_THROW(PhaseCollocation(p, CollocationOptions{5}), std::invalid_argument);
  CollocationOptions lgl3{5};
  lgl3.transcription = Transcription::kLobatto3;
  EXPECT_NO_THROW(PhaseCollocation(p, lgl3));  // its midpoint is a node
}

// Minimum time for a rest-to-rest move of d with an energy budget int u^2 dt <= E and no
// force limit: the least energy in time T is 12 d^2 / T^3, so T* = (12 d^2 / E)^(1/3).
TEST(ProblemTerms, IntegralConstraintGivesTheEnergyLimitedTime) {
  const double d = 1.0, E = 1.5;
  TrajectoryProblem p = testing::minimumTime(d);
  p.input_bounds = Box{Eigen::VectorXd::Constant(1, -kInf), Eigen::VectorXd::Constant(1, kInf)};
  addIntegralConstraint(p, "energy", ForceSquared{}, -kInf, E, "N^2 s");
  const study::SolveReport r = solveWith(p, CollocationOptions{21});
  ASSERT_TRUE(r.solver.converged()) << r.solver.message;
  EXPECT_NEAR(r.solver.objective, std::cbrt(12.0 * d * d / E), 1e-6);
  EXPECT_NEAR(r.trajectory.x(r.trajectory.numKnots() - 1, 2), E, 1e-7);
  EXPECT_TRUE(r.verified) << r.headline_error;
}

// Least energy for a rest-to-rest move of d = 1 in T = 1, mass free: u = m q'', so
// J = 12 m^2 d^2 / T^3, and with a Mayer term w / m the optimum is the interior
// m* = (w / 24)^(1/3): w = 81 puts it at 1.5, where J = 27 + 54 = 81. (Simpson's rule is
// exact here: the optimal force is linear in t.)
TEST(ProblemTerms, MayerTermOnTheDesignMovesItInside) {
  TrajectoryProblem p = testing::minimumEnergy(1.0, 1.0);
  p.param_bounds = Box{Eigen::VectorXd::Constant(1, 0.5), Eigen::VectorXd::Constant(1, 3.0)};
  addMayerCost(p, "light", InverseMass{}, 81.0);
  CollocationOptions options{11};
  options.quadrature = CostQuadrature::kCollocation;
  const study::SolveReport r = solveWith(p, options);
  ASSERT_TRUE(r.solver.converged()) << r.solver.message;
  EXPECT_NEAR(r.trajectory.p(0), 1.5, 1e-7);
  EXPECT_NEAR(r.solver.objective, 81.0, 1e-6);
}

// The same move with a design constraint m^2 >= m_0^2 and the mass otherwise free down to
// 0.5: the optimum is m_0, J = 12 m_0^2.
TEST(ProblemTerms, DesignConstraintBoundsTheMass) {
  const double m0 = 1.2;
  TrajectoryProblem p = testing::minimumEnergy(1.0, 1.0);
  p.param_bounds = Box{Eigen::VectorXd::Constant(1, 0.5), Eigen::VectorXd::Constant(1, 3.0)};
  addDesignConstraint(p, "mass_squared", MassSquared{}, m0 * m0, kInf, "kg^2");
  CollocationOptions options{11};
  options.quadrature = CostQuadrature::kCollocation;
  const study::SolveReport r = solveWith(p, options);
  ASSERT_TRUE(r.solver.converged()) << r.solver.message;
  EXPECT_NEAR(r.trajectory.p(0), m0, 1e-7);
  EXPECT_NEAR(r.solver.objective, 12.0 * m0 * m0, 1e-6);
}

// From q = 0 to q = 1 in T = 1 with the speeds free but equal at both ends, at least
// energy: coasting at v = 1 with no force, J = 0.
TEST(ProblemTerms, PeriodicityLetsTheSpeedsFloatTogether) {
  TrajectoryProblem p = testing::minimumEnergy(1.0, 1.0);
  p.initial = LinearKnotConstraint{Eigen::RowVector2d(1.0, 0.0), Eigen::VectorXd::Constant(1, 0.0)};
  p.final = LinearKnotConstraint{Eigen::RowVector2d(1.0, 0.0), Eigen::VectorXd::Constant(1, 1.0)};
  addPeriodicity(p, "same_speed", {1});
  const study::SolveReport r = solveWith(p, CollocationOptions{11});
  ASSERT_TRUE(r.solver.converged()) << r.solver.message;
  EXPECT_NEAR(r.solver.objective, 0.0, 1e-9);
  EXPECT_NEAR(r.trajectory.x(0, 1), 1.0, 1e-7);
  EXPECT_NEAR(r.trajectory.x(10, 1), 1.0, 1e-7);
}

}  // namespace
}  // namespace coopt
