// nn/gemm_kernels.h at the build's own target (x86-64-v3 unless STRIDER_ARCH
// or STRIDER_NATIVE says otherwise).
#define Eigen EigenBaseline
#define STRIDER_GEMM_ISA_NAMESPACE baseline
#include "nn/gemm_kernels_impl.h"

namespace strider::nn {
extern const GemmKernels<float> kGemmBaselineF;
extern const GemmKernels<double> kGemmBaselineD;
const GemmKernels<float> kGemmBaselineF = baseline::kernels<float>("baseline");
const GemmKernels<double> kGemmBaselineD = baseline::kernels<double>("baseline");
}  // namespace strider::nn
