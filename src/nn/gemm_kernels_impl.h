// The kernels of nn/gemm_kernels.h, included once per ISA by
// gemm_kernels_<isa>.cpp after it renames Eigen's namespace. Each block is
// one single-threaded Eigen product over maps of the caller's buffers: the
// same product nn/gemm.h ran on blocks before the kernels moved here.
#pragma once
#include <Eigen/Core>

#include "nn/gemm_kernels.h"

namespace strider::nn::STRIDER_GEMM_ISA_NAMESPACE {

template <typename T>
using RowMatrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
template <typename T>
using In = Eigen::Map<const RowMatrix<T>, 0, Eigen::OuterStride<>>;
template <typename T>
using Out = Eigen::Map<RowMatrix<T>, 0, Eigen::OuterStride<>>;

template <typename T>
void nt(const T* a, long lda, const T* b, long ldb, T* c, long ldc, long n, long k, long m, T alpha) {
  Out<T>(c, n, m, Eigen::OuterStride<>(ldc)).noalias() = (In<T>(a, n, k, Eigen::OuterStride<>(lda)) * In<T>(b, m, k, Eigen::OuterStride<>(ldb)).transpose()) * alpha;
}
template <typename T>
void nn(const T* a, long lda, const T* b, long ldb, T* c, long ldc, long n, long k, long m, T alpha) {
  Out<T>(c, n, m, Eigen::OuterStride<>(ldc)).noalias() = (In<T>(a, n, k, Eigen::OuterStride<>(lda)) * In<T>(b, k, m, Eigen::OuterStride<>(ldb))) * alpha;
}
template <typename T>
void tn_add(const T* a, long lda, const T* b, long ldb, T* c, long ldc, long n, long k, long m, T alpha) {
  Out<T>(c, n, m, Eigen::OuterStride<>(ldc)).noalias() += (In<T>(a, k, n, Eigen::OuterStride<>(lda)).transpose() * In<T>(b, k, m, Eigen::OuterStride<>(ldb))) * alpha;
}

// This ISA's tables, named by its namespace (gemm_dispatch.cpp picks one).
extern const GemmKernels<float> kGemmF;
extern const GemmKernels<double> kGemmD;
const GemmKernels<float> kGemmF = {STRIDER_GEMM_ISA_NAME, &nt<float>, &nn<float>, &tn_add<float>};
const GemmKernels<double> kGemmD = {STRIDER_GEMM_ISA_NAME, &nt<double>, &nn<double>, &tn_add<double>};

}  // namespace strider::nn::STRIDER_GEMM_ISA_NAMESPACE
