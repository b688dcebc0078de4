// HessianJet's unrolled kernels for the widths 17 to 24.
#include "compiled_hessian_jet_kernels.h"

namespace coopt::internal {

template struct CompiledHessianJetKernels<17>;
template struct CompiledHessianJetKernels<18>;
template struct CompiledHessianJetKernels<19>;
template struct CompiledHessianJetKernels<20>;
template struct CompiledHessianJetKernels<21>;
template struct CompiledHessianJetKernels<22>;
template struct CompiledHessianJetKernels<23>;
template struct CompiledHessianJetKernels<24>;
static_assert(compiledOnce(24) && !compiledOnce(25));

}  // namespace coopt::internal
