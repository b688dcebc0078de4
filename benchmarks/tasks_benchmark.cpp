// Set-up and evaluation of a shared-design NLP as tasks are added: K copies of the bat's
// thesis task (81 knots each) sharing its masses. Everything couples only through p, so
// both should grow linearly in K (benchmarks/README.md, docs/design-studies.md).
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "bat_perch_robust/bat_perch_robust.h"
#include "coopt/design_collocation.h"

namespace {

constexpr double kThesisPitch = -3.14159265358979323846 / 3.0;

coopt::CoDesignProblem copies(int k) {
  coopt::CoDesignProblem m;
  m.name = "copies";
  for (int i = 0; i < k; ++i)
    m.tasks.push_back({"copy" + std::to_string(i), coopt::bat_perch_robust::makeTask("copy", kThesisPitch, 0.0), 1.0});
  return m;
}

void BM_SharedDesignSetUp(benchmark::State& state) {
  const coopt::CoDesignProblem problem = copies(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    coopt::DesignCollocation nlp(problem);
    benchmark::DoNotOptimize(nlp.numVariables());
  }
  state.counters["variables"] = coopt::DesignCollocation(problem).numVariables();
}
BENCHMARK(BM_SharedDesignSetUp)->ArgName("tasks")->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);

// One Hessian of the Lagrangian at the guess (its Jacobian evaluated first, as Ipopt does).
void BM_SharedDesignHessian(benchmark::State& state) {
  coopt::DesignCollocation nlp(copies(static_cast<int>(state.range(0))));
  nlp.setThreads(1);
  const Eigen::VectorXd z = nlp.initialPoint();
  const Eigen::VectorXd lambda = Eigen::VectorXd::Constant(nlp.numConstraints(), 0.5);
  std::vector<double> jac(nlp.jacobianRows().size()), hess(nlp.hessianRows().size());
  nlp.jacobianValues(z.data(), jac.data());
  for (auto _ : state) benchmark::DoNotOptimize(nlp.hessianValues(z.data(), 1.0, lambda.data(), hess.data()));
}
BENCHMARK(BM_SharedDesignHessian)->ArgName("tasks")->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);

}  // namespace
