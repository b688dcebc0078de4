// The unrolled HessianJet kernels, compiled once in the core library for the widths
// compiledOnce() lists (see coopt/hessian_jet_kernels.h for why), split over two files
// so that a parallel build compiles them side by side.
#pragma once

#include "coopt/hessian_jet.h"

namespace coopt::internal {

template <int N>
using Unrolled = HessianJetKernels<N, true>;

// Each kernel is compiled twice on x86-64, for AVX2 and for the baseline, and the loader
// picks the one the processor runs (GCC's target_clones, an ifunc): no flag is forced on
// the build or its users. AVX2 without FMA only widens the packets, so both give the same
// bits (hessian_jet_kernels_test checks against the run-time loops); flatten inlines the
// loops into each clone, so they are compiled for its instructions (the bat plant's
// Hessian: 7.2 -> 6.5 us).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define COOPT_KERNEL_TARGETS __attribute__((flatten, target_clones("avx2", "default")))
#else
#define COOPT_KERNEL_TARGETS
#endif

template <int N>
COOPT_KERNEL_TARGETS void CompiledHessianJetKernels<N>::constant(double value, Jet& r) {
  Unrolled<N>::constant(value, r);
}
template <int N>
COOPT_KERNEL_TARGETS void CompiledHessianJetKernels<N>::copy(const Jet& f, Jet& r) {
  Unrolled<N>::copy(f, r);
}
template <int N>
COOPT_KERNEL_TARGETS void CompiledHessianJetKernels<N>::add(const Jet& f, const Jet& g, Jet& r) {
  Unrolled<N>::add(f, g, r);
}
template <int N>
COOPT_KERNEL_TARGETS void CompiledHessianJetKernels<N>::subtract(const Jet& f, const Jet& g, Jet& r) {
  Unrolled<N>::subtract(f, g, r);
}
template <int N>
COOPT_KERNEL_TARGETS void CompiledHessianJetKernels<N>::scale(const Jet& f, double s, double value, Jet& r) {
  Unrolled<N>::scale(f, s, value, r);
}
template <int N>
COOPT_KERNEL_TARGETS void CompiledHessianJetKernels<N>::product(const Jet& f, const Jet& g, Jet& r) {
  Unrolled<N>::product(f, g, r);
}
template <int N>
COOPT_KERNEL_TARGETS void CompiledHessianJetKernels<N>::quotient(const Jet& f, const Jet& g, Jet& q) {
  Unrolled<N>::quotient(f, g, q);
}
template <int N>
COOPT_KERNEL_TARGETS void CompiledHessianJetKernels<N>::unary(const Jet& f, double value, double d1, double d2, Jet& r) {
  Unrolled<N>::unary(f, value, d1, d2, r);
}
template <int N>
COOPT_KERNEL_TARGETS void CompiledHessianJetKernels<N>::binary(const Jet& f, const Jet& g, double value, double df,
                                          double dg, double dff, double dfg, double dgg, Jet& r) {
  Unrolled<N>::binary(f, g, value, df, dg, dff, dfg, dgg, r);
}

}  // namespace coopt::internal
