// Google Benchmark timings of the bat perching problem: one plant evaluation (double, Jet
// Jacobian and HessianJet weighted Hessian) and one evaluation of the 81-knot NLP's
// constraints, with and without their Jacobian, in the shared and the augmented
// formulations. See README.md.
#include <array>
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <benchmark/benchmark.h>

#include "bat_perch/bat_perch.h"
#include "bat_perch/bat_plant.h"
#include "coopt/autodiff_plant.h"
#include "coopt/collocation_options.h"
#include "coopt/phase_collocation.h"
#include "coopt/plant.h"
#include "coopt/trajectory_problem.h"

namespace {

// Link masses alpha = (10, 10, 30) g, in kg: inside the problem's mass bounds.
const Eigen::Vector3d kAlpha = Eigen::Vector3d(10.0, 10.0, 30.0) * 1e-3;

// A fixed state inside Table 4.1's bounds, every entry non-zero so that no sin/cos or
// product term is trivially zero, and inputs inside Table 4.2's limits.
constexpr std::array<double, 12> kState = {-2.0, 0.05, -0.1, 0.3, -0.2, 0.01,
                                           -8.0, 0.4,  -0.6, 1.5, -1.0, 0.05};
constexpr std::array<double, 3> kInput = {0.01, 0.0001, -0.005};

void BM_BatDynamics(benchmark::State& state) {
  const coopt::TrajectoryProblem problem = coopt::bat_perch::makeProblem();
  const coopt::Plant& plant = *problem.plant;
  std::array<double, 12> xdot{};
  for (auto _ : state) {
    plant.dynamics(kState.data(), kInput.data(), kAlpha.data(), xdot.data());
    benchmark::DoNotOptimize(xdot.data());
    benchmark::ClobberMemory();
  }
  if (!std::isfinite(xdot[6])) state.SkipWithError("non-finite dynamics");
}
BENCHMARK(BM_BatDynamics);

void BM_BatDynamicsJacobian(benchmark::State& state) {
  const coopt::TrajectoryProblem problem = coopt::bat_perch::makeProblem();
  const coopt::Plant& plant = *problem.plant;
  std::array<double, 12> xdot{};
  Eigen::MatrixXd jacobian(plant.numStates(), plant.jacobianCols());  // 12 x 18, sized once
  for (auto _ : state) {
    plant.dynamicsJacobian(kState.data(), kInput.data(), kAlpha.data(), xdot.data(), jacobian);
    benchmark::DoNotOptimize(xdot.data());
    benchmark::DoNotOptimize(jacobian.data());
    benchmark::ClobberMemory();
  }
  if (!jacobian.allFinite()) state.SkipWithError("non-finite Jacobian");
}
BENCHMARK(BM_BatDynamicsJacobian);

// The weighted Hessian sum_i w_i d^2 f_i / d[x; u; alpha]^2 (18 x 18) with every weight
// non-zero, so that no row is skipped: the per-knot cost of an exact Lagrangian Hessian.
void BM_BatDynamicsHessian(benchmark::State& state) {
  const coopt::TrajectoryProblem problem = coopt::bat_perch::makeProblem();
  const coopt::Plant& plant = *problem.plant;
  std::array<double, 12> weights{};
  for (int i = 0; i < 12; ++i) weights[i] = (i % 2 == 0 ? 1.0 : -1.0) * (1.0 + 0.1 * i);
  Eigen::MatrixXd hessian(plant.jacobianCols(), plant.jacobianCols());  // sized once
  for (auto _ : state) {
    plant.dynamicsHessian(kState.data(), kInput.data(), kAlpha.data(), weights.data(), hessian);
    benchmark::DoNotOptimize(hessian.data());
    benchmark::ClobberMemory();
  }
  if (!hessian.allFinite()) state.SkipWithError("non-finite Hessian");
}
BENCHMARK(BM_BatDynamicsHessian);

// The same Jacobian and Hessian from AutoDiffPlant on the composed dynamics (what the
// problem used before ManipulatorPlant): the reference the adapter's speed-up is against.
void BM_BatAutoDiffJacobian(benchmark::State& state) {
  const coopt::AutoDiffPlant<coopt::bat_perch::BatDynamics> plant;
  std::array<double, 12> xdot{};
  Eigen::MatrixXd jacobian(12, 18);
  for (auto _ : state) {
    plant.dynamicsJacobian(kState.data(), kInput.data(), kAlpha.data(), xdot.data(), jacobian);
    benchmark::DoNotOptimize(jacobian.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_BatAutoDiffJacobian);

void BM_BatAutoDiffHessian(benchmark::State& state) {
  const coopt::AutoDiffPlant<coopt::bat_perch::BatDynamics> plant;
  std::array<double, 12> weights{};
  for (int i = 0; i < 12; ++i) weights[i] = (i % 2 == 0 ? 1.0 : -1.0) * (1.0 + 0.1 * i);
  Eigen::MatrixXd hessian(18, 18);
  for (auto _ : state) {
    plant.dynamicsHessian(kState.data(), kInput.data(), kAlpha.data(), weights.data(), hessian);
    benchmark::DoNotOptimize(hessian.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_BatAutoDiffHessian);

// The problem's own initial guess with alpha = kAlpha, packed for nlp, and a second point
// that differs from it in every entry by a relative 1e-9, so that alternating between the
// two defeats the NLP's per-z knot cache without changing the work done.
std::array<Eigen::VectorXd, 2> twoPoints(const coopt::TrajectoryProblem& problem,
                                         const coopt::PhaseCollocation& nlp) {
  coopt::Trajectory guess = problem.initial_guess(nlp.numKnots());
  guess.p = kAlpha;
  const Eigen::VectorXd z0 = nlp.pack(guess);
  const Eigen::VectorXd z1 = z0.array() + 1e-9 * (1.0 + z0.array().abs());
  return {z0, z1};
}

coopt::CollocationOptions optionsFor(coopt::ParamFormulation formulation) {
  coopt::CollocationOptions options;  // default knots (81), equal steps, trapezoid
  options.formulation = formulation;
  return options;
}

// G(z) at a new point each iteration: every knot and midpoint dynamics evaluation, then
// the defects and boundary rows.
void BM_NlpConstraints(benchmark::State& state, coopt::ParamFormulation formulation) {
  const coopt::TrajectoryProblem problem = coopt::bat_perch::makeProblem();
  coopt::PhaseCollocation nlp(problem, optionsFor(formulation));
  const std::array<Eigen::VectorXd, 2> z = twoPoints(problem, nlp);
  std::vector<double> g(nlp.numConstraints());
  bool ok = true;
  long iteration = 0;
  for (auto _ : state) {
    ok = nlp.constraints(z[iteration++ & 1].data(), g.data()) && ok;
    benchmark::DoNotOptimize(g.data());
    benchmark::ClobberMemory();
  }
  if (!ok) state.SkipWithError("constraints returned false");
  state.counters["knots"] = nlp.numKnots();
  state.counters["constraints"] = nlp.numConstraints();
}
BENCHMARK_CAPTURE(BM_NlpConstraints, shared, coopt::ParamFormulation::kShared);
BENCHMARK_CAPTURE(BM_NlpConstraints, augmented, coopt::ParamFormulation::kAugmented);

// The objective's gradient at a new point each iteration: for the bat's minimum time, a
// constant the NLP keeps after the first call.
void BM_NlpObjectiveGradient(benchmark::State& state) {
  const coopt::TrajectoryProblem problem = coopt::bat_perch::makeProblem();
  coopt::PhaseCollocation nlp(problem, optionsFor(coopt::ParamFormulation::kShared));
  const std::array<Eigen::VectorXd, 2> z = twoPoints(problem, nlp);
  std::vector<double> grad(nlp.numVariables());
  bool ok = true;
  long iteration = 0;
  for (auto _ : state) {
    ok = nlp.objectiveGradient(z[iteration++ & 1].data(), grad.data()) && ok;
    benchmark::DoNotOptimize(grad.data());
    benchmark::ClobberMemory();
  }
  if (!ok) state.SkipWithError("objectiveGradient returned false");
}
BENCHMARK(BM_NlpObjectiveGradient);

// G(z) and its Jacobian values at a new point each iteration, in the order a solver asks
// for them: the constraints evaluate the knots' values, the Jacobian then re-evaluates them
// with Jets at the same z.
void BM_NlpConstraintsAndJacobian(benchmark::State& state, coopt::ParamFormulation formulation) {
  const coopt::TrajectoryProblem problem = coopt::bat_perch::makeProblem();
  coopt::PhaseCollocation nlp(problem, optionsFor(formulation));
  nlp.setThreads(static_cast<int>(state.range(0)));
  const std::array<Eigen::VectorXd, 2> z = twoPoints(problem, nlp);
  std::vector<double> g(nlp.numConstraints());
  std::vector<double> jac(nlp.jacobianRows().size());
  bool ok = true;
  long iteration = 0;
  const long jacobians_before = nlp.nodeJacobianEvaluations();
  for (auto _ : state) {
    const double* zi = z[iteration++ & 1].data();
    ok = nlp.constraints(zi, g.data()) && ok;
    ok = nlp.jacobianValues(zi, jac.data()) && ok;
    benchmark::DoNotOptimize(g.data());
    benchmark::DoNotOptimize(jac.data());
    benchmark::ClobberMemory();
  }
  if (!ok) state.SkipWithError("constraints or jacobianValues returned false");
  // Knot Jacobian evaluations per iteration: numKnots() when the cache hid nothing.
  state.counters["knot_jacobians_per_iter"] =
      iteration > 0 ? static_cast<double>(nlp.nodeJacobianEvaluations() - jacobians_before) /
                          static_cast<double>(iteration)
                    : 0.0;
  state.counters["nonzeros"] = static_cast<double>(jac.size());
}
BENCHMARK_CAPTURE(BM_NlpConstraintsAndJacobian, shared, coopt::ParamFormulation::kShared)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime();
BENCHMARK_CAPTURE(BM_NlpConstraintsAndJacobian, augmented, coopt::ParamFormulation::kAugmented)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime();

// The Hessian of the Lagrangian at a new point each iteration, with every multiplier
// non-zero: the node Jacobians it needs, 80 midpoint Jacobians and Hessians, 81 knot
// Hessians, and the chain rule of each interval; on 1 and 2 threads (wall time).
void BM_NlpHessian(benchmark::State& state, coopt::ParamFormulation formulation) {
  const coopt::TrajectoryProblem problem = coopt::bat_perch::makeProblem();
  coopt::PhaseCollocation nlp(problem, optionsFor(formulation));
  nlp.setThreads(static_cast<int>(state.range(0)));
  const std::array<Eigen::VectorXd, 2> z = twoPoints(problem, nlp);
  const Eigen::VectorXd lambda = Eigen::VectorXd::LinSpaced(nlp.numConstraints(), -1.0, 1.0);
  std::vector<double> hess(nlp.hessianRows().size());
  bool ok = true;
  long iteration = 0;
  for (auto _ : state) {
    ok = nlp.hessianValues(z[iteration++ & 1].data(), 1.0, lambda.data(), hess.data()) && ok;
    benchmark::DoNotOptimize(hess.data());
    benchmark::ClobberMemory();
  }
  if (!ok) state.SkipWithError("hessianValues returned false");
  state.counters["nonzeros"] = static_cast<double>(hess.size());
}
BENCHMARK_CAPTURE(BM_NlpHessian, shared, coopt::ParamFormulation::kShared)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime();
BENCHMARK_CAPTURE(BM_NlpHessian, augmented, coopt::ParamFormulation::kAugmented)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime();

}  // namespace
