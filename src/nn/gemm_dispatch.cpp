#include <cstdlib>
#include <cstring>

#include "nn/gemm_kernels.h"

namespace strider::nn {

namespace baseline {
extern const GemmKernels<float> kGemmF;
extern const GemmKernels<double> kGemmD;
}  // namespace baseline
namespace avx512 {
extern const GemmKernels<float> kGemmF;
extern const GemmKernels<double> kGemmD;
}  // namespace avx512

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
  static const GemmKernels<float>& k = choose(baseline::kGemmF, avx512::kGemmF);
  return k;
}
template <>
const GemmKernels<double>& gemm_kernels<double>() {
  static const GemmKernels<double>& k = choose(baseline::kGemmD, avx512::kGemmD);
  return k;
}

template <>
const GemmKernels<float>* gemm_kernels_for<float>(const char* isa) {
  if (std::strcmp(isa, "baseline") == 0) return &baseline::kGemmF;
  if (std::strcmp(isa, "avx512") == 0 && cpu_has_avx512()) return &avx512::kGemmF;
  return nullptr;
}
template <>
const GemmKernels<double>* gemm_kernels_for<double>(const char* isa) {
  if (std::strcmp(isa, "baseline") == 0) return &baseline::kGemmD;
  if (std::strcmp(isa, "avx512") == 0 && cpu_has_avx512()) return &avx512::kGemmD;
  return nullptr;
}

}  // namespace strider::nn
