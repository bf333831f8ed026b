// The kernels of nn/gemm_kernels.h, included once per ISA by
// gemm_kernels_<isa>.cpp after it renames Eigen's namespace. Each block is
// one single-threaded Eigen product over maps of the caller's buffers: the
// same product nn/gemm.h ran on blocks before the kernels moved here.
//
// Eigen evaluates `(a·b)·α` into a column-major temporary and scales it into
// the row-major output. The kernels keep that order of operations, so every
// bit is as before (the goldens and the shipped weights' training depend on
// it; a row-major product takes other register paths), but the temporary is
// this thread's scratch buffer, not a fresh allocation per block.
//
// The sanitized build compiles these two files without AddressSanitizer's
// instrumentation (CMakeLists.txt), which slowed Eigen's inner loops (the
// demo's synthesis there: 25.7 s with it, 23.1 s without, docs/reliability.md).
// Each call instead asks ASan whether
// every byte of the three regions it reads or writes is addressable, and
// reports the first one that is not as instrumentation would
// (check_region), so a caller's wrong size or stride is still caught.
#pragma once
#include <Eigen/Core>

#include "nn/gemm_kernels.h"

#if defined(STRIDER_GEMM_ASAN_REGIONS)
#include <sanitizer/asan_interface.h>
#endif

namespace strider::nn::STRIDER_GEMM_ISA_NAMESPACE {

template <typename T>
using RowMatrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
template <typename T>
using ColMatrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor>;
template <typename T>
using In = Eigen::Map<const RowMatrix<T>, 0, Eigen::OuterStride<>>;
template <typename T>
using Out = Eigen::Map<RowMatrix<T>, 0, Eigen::OuterStride<>>;
template <typename T>
using Scratch = Eigen::Map<ColMatrix<T>, Eigen::AlignedMax>;

// The elements of a row-major (rows, cols) view with row stride `ld`: from
// its first element to its last.
inline long spanned(long rows, long cols, long ld) { return rows > 0 && cols > 0 ? (rows - 1) * ld + cols : 0; }

template <typename T>
void check_region([[maybe_unused]] const T* p, [[maybe_unused]] long rows, [[maybe_unused]] long cols, [[maybe_unused]] long ld,
                  [[maybe_unused]] bool write) {
#if defined(STRIDER_GEMM_ASAN_REGIONS)
  const size_t bytes = size_t(spanned(rows, cols, ld)) * sizeof(T);
  if (bytes == 0) return;
  if (void* bad = __asan_region_is_poisoned(const_cast<T*>(p), bytes))
    __asan_report_error(__builtin_return_address(0), __builtin_frame_address(0), __builtin_frame_address(0), bad, write ? 1 : 0,
                        sizeof(T));
#endif
}

// An (n, m) column-major buffer of this thread's, reused across calls, laid
// out and aligned as Eigen's own temporary was: a small product's
// coefficient loop splits packets from single elements by alignment.
template <typename T>
Scratch<T> scratch(long n, long m) {
  thread_local ColMatrix<T> buffer;
  if (buffer.size() < n * m) buffer.resize(n * m, 1);
  return Scratch<T>(buffer.data(), n, m);
}

template <typename T>
void nt(const T* a, long lda, const T* b, long ldb, T* c, long ldc, long n, long k, long m, T alpha) {
  check_region(a, n, k, lda, false), check_region(b, m, k, ldb, false), check_region(c, n, m, ldc, true);
  Scratch<T> t = scratch<T>(n, m);
  t.noalias() = In<T>(a, n, k, Eigen::OuterStride<>(lda)) * In<T>(b, m, k, Eigen::OuterStride<>(ldb)).transpose();
  Out<T>(c, n, m, Eigen::OuterStride<>(ldc)) = t * alpha;
}
template <typename T>
void nn(const T* a, long lda, const T* b, long ldb, T* c, long ldc, long n, long k, long m, T alpha) {
  check_region(a, n, k, lda, false), check_region(b, k, m, ldb, false), check_region(c, n, m, ldc, true);
  Scratch<T> t = scratch<T>(n, m);
  t.noalias() = In<T>(a, n, k, Eigen::OuterStride<>(lda)) * In<T>(b, k, m, Eigen::OuterStride<>(ldb));
  Out<T>(c, n, m, Eigen::OuterStride<>(ldc)) = t * alpha;
}
template <typename T>
void tn_add(const T* a, long lda, const T* b, long ldb, T* c, long ldc, long n, long k, long m, T alpha) {
  check_region(a, k, n, lda, false), check_region(b, k, m, ldb, false), check_region(c, n, m, ldc, true);
  Scratch<T> t = scratch<T>(n, m);
  t.noalias() = In<T>(a, k, n, Eigen::OuterStride<>(lda)).transpose() * In<T>(b, k, m, Eigen::OuterStride<>(ldb));
  Out<T>(c, n, m, Eigen::OuterStride<>(ldc)) += t * alpha;
}

// This ISA's tables, named by its namespace (gemm_dispatch.cpp picks one).
extern const GemmKernels<float> kGemmF;
extern const GemmKernels<double> kGemmD;
const GemmKernels<float> kGemmF = {STRIDER_GEMM_ISA_NAME, &nt<float>, &nn<float>, &tn_add<float>};
const GemmKernels<double> kGemmD = {STRIDER_GEMM_ISA_NAME, &nt<double>, &nn<double>, &tn_add<double>};

}  // namespace strider::nn::STRIDER_GEMM_ISA_NAMESPACE
