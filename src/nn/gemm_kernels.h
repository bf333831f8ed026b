// One block of each matrix product (nn/gemm.h), compiled once per ISA and
// chosen at run time (issue 17): a portable build runs on any x86-64-v3 CPU
// and still uses AVX-512 where the CPU has it.
//   nt:     C = α·A·Bᵀ    A (n, k) row stride lda, B (m, k) ldb, C (n, m) ldc
//   nn:     C = α·A·B     A (n, k) lda,            B (k, m) ldb, C (n, m) ldc
//   tn_add: C += α·Aᵀ·B   A (k, n) lda,            B (k, m) ldb, C (n, m) ldc
// All row-major. The kernels see raw pointers only: each ISA's translation
// unit renames Eigen's namespace, so its inline templates never merge with
// another ISA's at link time (the one-definition rule would otherwise let
// the linker keep an AVX-512 body for the baseline's call).
#pragma once

namespace strider::nn {

template <typename T>
struct GemmKernels {
  const char* isa;
  void (*nt)(const T* a, long lda, const T* b, long ldb, T* c, long ldc, long n, long k, long m, T alpha);
  void (*nn)(const T* a, long lda, const T* b, long ldb, T* c, long ldc, long n, long k, long m, T alpha);
  void (*tn_add)(const T* a, long lda, const T* b, long ldb, T* c, long ldc, long n, long k, long m, T alpha);
};

// The best kernels this CPU runs, chosen once by cpuid; STRIDER_GEMM_ISA=baseline forces the build's own.
template <typename T>
const GemmKernels<T>& gemm_kernels();

// The kernels of each ISA this build has (baseline first), for tests and benchmarks.
template <typename T>
const GemmKernels<T>* gemm_kernels_for(const char* isa);

}  // namespace strider::nn
