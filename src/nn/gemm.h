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
#include "nn/tensor.h"

namespace strider::nn {

constexpr long kGemmRows = 32;
constexpr double kGemmSerialFlops = 1 << 18;

inline long gemm_grain(long rows, double flops) { return flops < kGemmSerialFlops ? std::max(rows, 1L) : kGemmRows; }

template <typename T, typename A, typename B>
void gemm_nt(const A& a, const B& b, Matrix<T>& c) {
  c.resize(a.rows(), b.rows());
  const double flops = double(a.rows()) * double(a.cols()) * double(b.rows());
  parallel_for(
      long(a.rows()), gemm_grain(long(a.rows()), flops),
      [&](long r0, long r1) { c.middleRows(r0, r1 - r0).noalias() = a.middleRows(r0, r1 - r0) * b.transpose(); }, Chunks::Short);
}

template <typename T, typename A, typename B>
void gemm_nn(const A& a, const B& b, Matrix<T>& c) {
  c.resize(a.rows(), b.cols());
  const double flops = double(a.rows()) * double(a.cols()) * double(b.cols());
  parallel_for(
      long(a.rows()), gemm_grain(long(a.rows()), flops),
      [&](long r0, long r1) { c.middleRows(r0, r1 - r0).noalias() = a.middleRows(r0, r1 - r0) * b; }, Chunks::Short);
}

template <typename T, typename A, typename B>
void gemm_tn_add(const A& a, const B& b, Matrix<T>& c) {
  const double flops = double(a.rows()) * double(a.cols()) * double(b.cols());
  parallel_for(
      long(c.rows()), gemm_grain(long(c.rows()), flops),
      [&](long r0, long r1) { c.middleRows(r0, r1 - r0).noalias() += a.middleCols(r0, r1 - r0).transpose() * b; }, Chunks::Short);
}

}  // namespace strider::nn
