#include <cstdlib>
#include <cstring>

#include "nn/gemm_kernels.h"

namespace strider::nn {

extern const GemmKernels<float> kGemmBaselineF, kGemmAvx512F;
extern const GemmKernels<double> kGemmBaselineD, kGemmAvx512D;

namespace {

bool cpu_has_avx512() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq") &&
         __builtin_cpu_supports("avx512vl");
}

bool forced_baseline() {
  const char* v = std::getenv("STRIDER_GEMM_ISA");
  return v && std::strcmp(v, "baseline") == 0;
}

template <typename T>
const GemmKernels<T>& choose(const GemmKernels<T>& baseline, const GemmKernels<T>& avx512) {
  return !forced_baseline() && cpu_has_avx512() ? avx512 : baseline;
}

}  // namespace

template <>
const GemmKernels<float>& gemm_kernels<float>() {
  static const GemmKernels<float>& k = choose(kGemmBaselineF, kGemmAvx512F);
  return k;
}
template <>
const GemmKernels<double>& gemm_kernels<double>() {
  static const GemmKernels<double>& k = choose(kGemmBaselineD, kGemmAvx512D);
  return k;
}

template <>
const GemmKernels<float>* gemm_kernels_for<float>(const char* isa) {
  if (std::strcmp(isa, "baseline") == 0) return &kGemmBaselineF;
  if (std::strcmp(isa, "avx512") == 0 && cpu_has_avx512()) return &kGemmAvx512F;
  return nullptr;
}
template <>
const GemmKernels<double>* gemm_kernels_for<double>(const char* isa) {
  if (std::strcmp(isa, "baseline") == 0) return &kGemmBaselineD;
  if (std::strcmp(isa, "avx512") == 0 && cpu_has_avx512()) return &kGemmAvx512D;
  return nullptr;
}

}  // namespace strider::nn
