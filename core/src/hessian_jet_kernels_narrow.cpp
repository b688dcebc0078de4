// HessianJet's unrolled kernels for the widths 1 to 16.
#include "compiled_hessian_jet_kernels.h"

namespace coopt::internal {

template struct CompiledHessianJetKernels<1>;
template struct CompiledHessianJetKernels<2>;
template struct CompiledHessianJetKernels<3>;
template struct CompiledHessianJetKernels<4>;
template struct CompiledHessianJetKernels<5>;
template struct CompiledHessianJetKernels<6>;
template struct CompiledHessianJetKernels<7>;
template struct CompiledHessianJetKernels<8>;
template struct CompiledHessianJetKernels<9>;
template struct CompiledHessianJetKernels<10>;
template struct CompiledHessianJetKernels<11>;
template struct CompiledHessianJetKernels<12>;
template struct CompiledHessianJetKernels<13>;
template struct CompiledHessianJetKernels<14>;
template struct CompiledHessianJetKernels<15>;
template struct CompiledHessianJetKernels<16>;
static_assert(compiledOnce(1) && !compiledOnce(0));

}  // namespace coopt::internal
