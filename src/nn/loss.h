// Losses and the L1 weight penalty, each returning the value and writing the
// gradient with respect to its input.
//   MSE: L = mean((y − t)²) over all elements, dy = 2(y − t)/count
//   masked MSE: L = Σ_r m_r Σ_c (y_rc − t_rc)² / (C · Σ_r m_r), m_r ∈ {0, 1}
//        per row; dy = 2 m_r (y − t) / (C · Σ m). Rows of padding (a short
//        clip's window filled with its last frame) carry no loss
//   L1:  L = mean(|y − t|),                     dy = sign(y − t)/count
//   L1 penalty: P = α·Σ|θ|, dθ += α·sign(θ)
#pragma once
#include <cstdint>
#include <vector>

#include "nn/tensor.h"

namespace strider::nn {

template <typename T>
T mse_loss(const Matrix<T>& y, const Matrix<T>& target, Matrix<T>& dy) {
  Matrix<T> diff = y - target;
  T count = T(diff.size());
  dy = diff * (T(2) / count);
  return diff.squaredNorm() / count;
}

// y, target (R, C); row_mask (R) of 0/1. No row counted: L = 0, dy = 0.
template <typename T>
T masked_mse_loss(const Matrix<T>& y, const Matrix<T>& target, const std::vector<uint8_t>& row_mask, Matrix<T>& dy) {
  Matrix<T> diff = y - target;
  size_t rows = 0;
  for (Eigen::Index r = 0; r < diff.rows(); ++r)
    if (row_mask[size_t(r)])
      ++rows;
    else
      diff.row(r).setZero();
  const T count = T(rows) * T(diff.cols());
  if (rows == 0) {
    dy = Matrix<T>::Zero(diff.rows(), diff.cols());
    return T(0);
  }
  dy = diff * (T(2) / count);
  return diff.squaredNorm() / count;
}

template <typename T>
T l1_loss(const Matrix<T>& y, const Matrix<T>& target, Matrix<T>& dy) {
  Matrix<T> diff = y - target;
  T count = T(diff.size());
  dy = diff.unaryExpr([](T v) { return T((v > 0) - (v < 0)); }) / count;
  return diff.cwiseAbs().sum() / count;
}

template <typename T>
T l1_penalty(Param<T>& p, T alpha) {
  p.grad += alpha * p.value.unaryExpr([](T v) { return T((v > 0) - (v < 0)); });
  return alpha * p.value.cwiseAbs().sum();
}

}  // namespace strider::nn
