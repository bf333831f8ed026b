// Matrix products on the process's pool (core/parallel.h). Eigen's own
// threading is off (EIGEN_DONT_PARALLELIZE): it brought a second pool and
// sized its blocking by the thread count, so results changed with it. Here
// the output is cut into fixed blocks of kGemmRows rows; each block is one
// single-threaded Eigen product, so every element is summed in the same
// order whatever the number of threads.
//   gemm_nt:     C = A·Bᵀ    A (N, K), B (M, K), C (N, M)   blocks of A's rows
//   gemm_nn:     C = A·B     A (N, K), B (K, M), C (N, M)   blocks of A's rows
//   gemm_tn_add: C += Aᵀ·B   A (N, M), B (N, K), C (M, K)   blocks of C's rows
// Products under kGemmSerialFlops multiply-adds run as one block: the pool's
// hand-off costs more than they do.
#pragma once
#include "core/parallel.h"
#include "nn/gemm_kernels.h"
#include "nn/tensor.h"

namespace strider::nn {

constexpr long kGemmRows = 32;
constexpr double kGemmSerialFlops = 1 << 18;

inline long gemm_grain(long rows, double flops) { return flops < kGemmSerialFlops ? std::max(rows, 1L) : kGemmRows; }

// The products take plain row-major matrices (blocks of them are views
// with a row stride); each block runs on the CPU's best kernel
// (nn/gemm_kernels.h).
template <typename T>
void gemm_nt(const Matrix<T>& a, const Matrix<T>& b, Matrix<T>& c) {
  c.resize(a.rows(), b.rows());
  const double flops = double(a.rows()) * double(a.cols()) * double(b.rows());
  const GemmKernels<T>& k = gemm_kernels<T>();
  parallel_for(
      long(a.rows()), gemm_grain(long(a.rows()), flops),
      [&](long r0, long r1) {
        k.nt(a.data() + r0 * a.cols(), long(a.cols()), b.data(), long(b.cols()), c.data() + r0 * c.cols(), long(c.cols()), r1 - r0,
             long(a.cols()), long(b.rows()), T(1));
      },
      Chunks::Short);
}

template <typename T>
void gemm_nn(const Matrix<T>& a, const Matrix<T>& b, Matrix<T>& c) {
  c.resize(a.rows(), b.cols());
  const double flops = double(a.rows()) * double(a.cols()) * double(b.cols());
  const GemmKernels<T>& k = gemm_kernels<T>();
  parallel_for(
      long(a.rows()), gemm_grain(long(a.rows()), flops),
      [&](long r0, long r1) {
        k.nn(a.data() + r0 * a.cols(), long(a.cols()), b.data(), long(b.cols()), c.data() + r0 * c.cols(), long(c.cols()), r1 - r0,
             long(a.cols()), long(b.cols()), T(1));
      },
      Chunks::Short);
}

template <typename T>
void gemm_tn_add(const Matrix<T>& a, const Matrix<T>& b, Matrix<T>& c) {
  const double flops = double(a.rows()) * double(a.cols()) * double(b.cols());
  const GemmKernels<T>& k = gemm_kernels<T>();
  parallel_for(
      long(c.rows()), gemm_grain(long(c.rows()), flops),
      [&](long r0, long r1) {
        k.tn_add(a.data() + r0, long(a.cols()), b.data(), long(b.cols()), c.data() + r0 * c.cols(), long(c.cols()), r1 - r0,
                 long(a.rows()), long(b.cols()), T(1));
      },
      Chunks::Short);
}

// Single-threaded products of row-major views (a matrix or a block of one,
// with its row stride) on the CPU's best kernels, for work the caller has
// already spread over the pool (attention's (batch, head) pairs):
//   block_nt:     c = α·a·bᵀ     block_nn: c = α·a·b     block_tn_add: c += α·aᵀ·b
template <typename T, typename A, typename B, typename C>
void block_nt(const A& a, const B& b, C&& c, T alpha) {
  gemm_kernels<T>().nt(a.data(), long(a.outerStride()), b.data(), long(b.outerStride()), c.data(), long(c.outerStride()), long(a.rows()),
                       long(a.cols()), long(b.rows()), alpha);
}
template <typename T, typename A, typename B, typename C>
void block_nn(const A& a, const B& b, C&& c, T alpha) {
  gemm_kernels<T>().nn(a.data(), long(a.outerStride()), b.data(), long(b.outerStride()), c.data(), long(c.outerStride()), long(a.rows()),
                       long(a.cols()), long(b.cols()), alpha);
}
template <typename T, typename A, typename B, typename C>
void block_tn_add(const A& a, const B& b, C&& c, T alpha) {
  gemm_kernels<T>().tn_add(a.data(), long(a.outerStride()), b.data(), long(b.outerStride()), c.data(), long(c.outerStride()), long(a.cols()),
                           long(a.rows()), long(b.cols()), alpha);
}

}  // namespace strider::nn
