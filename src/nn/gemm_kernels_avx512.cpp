// nn/gemm_kernels.h for AVX-512 CPUs: this file alone is compiled with
// -march=x86-64-v4 (CMakeLists.txt) and only called where cpuid says the CPU
// has AVX-512 F, BW, DQ and VL (gemm_dispatch.cpp).
#define Eigen EigenAvx512
#define STRIDER_GEMM_ISA_NAMESPACE avx512
#define STRIDER_GEMM_ISA_NAME "avx512"
#include "nn/gemm_kernels_impl.h"
