// nn/gemm_kernels.h at the build's own target (x86-64-v3 unless STRIDER_ARCH
// or STRIDER_NATIVE says otherwise).
#define Eigen EigenBaseline
#define STRIDER_GEMM_ISA_NAMESPACE baseline
#define STRIDER_GEMM_ISA_NAME "baseline"
#include "nn/gemm_kernels_impl.h"
