// Google Benchmark timings of one HessianJet product r = f g (the bat plant's most frequent
// operation), through the kernels a plant calls (compiled once in the core library for the
// widths 1 to 24, run-time loops above) and through the run-time loops themselves, to show
// what compiling them unrolled gives. See README.md.
#include <random>

#include <benchmark/benchmark.h>

#include "coopt/hessian_jet.h"

namespace {

template <int N>
coopt::HessianJet<N> randomJet(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  coopt::HessianJet<N> f(1.0 + 0.1 * u(rng));
  for (int i = 0; i < N; ++i) f.v(i) = u(rng);
  for (int j = 0; j < N; ++j)
    for (int i = j; i < N; ++i) f.h(i, j) = u(rng);
  return f;
}

// Kernels: internal::HessianJetKernelsFor<N> (what operator* calls) or the run-time loops.
template <int N, typename Kernels>
void productOf(benchmark::State& state) {
  std::mt19937 rng(N);
  const coopt::HessianJet<N> f = randomJet<N>(rng), g = randomJet<N>(rng);
  coopt::HessianJet<N> r;
  for (auto _ : state) {
    Kernels::product(f, g, r);
    benchmark::DoNotOptimize(r.h.data());
    benchmark::ClobberMemory();
  }
}

template <int N>
void BM_HessianJetProduct(benchmark::State& state) {
  productOf<N, coopt::internal::HessianJetKernelsFor<N>>(state);
}
template <int N>
void BM_HessianJetProductRunTimeLoops(benchmark::State& state) {
  productOf<N, coopt::internal::HessianJetKernels<N, false>>(state);
}
BENCHMARK_TEMPLATE(BM_HessianJetProduct, 8);
BENCHMARK_TEMPLATE(BM_HessianJetProduct, 12);
BENCHMARK_TEMPLATE(BM_HessianJetProduct, 24);
BENCHMARK_TEMPLATE(BM_HessianJetProduct, 28);  // above compiledOnce(): the run-time loops
BENCHMARK_TEMPLATE(BM_HessianJetProductRunTimeLoops, 8);
BENCHMARK_TEMPLATE(BM_HessianJetProductRunTimeLoops, 12);
BENCHMARK_TEMPLATE(BM_HessianJetProductRunTimeLoops, 24);

}  // namespace
