// Losses and the L1 weight penalty, each returning the value and writing the
// gradient with respect to its input.
//   MSE: L = mean((y − t)²) over all elements, dy = 2(y − t)/count
//   L1:  L = mean(|y − t|),                     dy = sign(y − t)/count
//   L1 penalty: P = α·Σ|θ|, dθ += α·sign(θ)
#pragma once
#include "nn/tensor.h"

namespace strider::nn {

template <typename T>
T mse_loss(const Matrix<T>& y, const Matrix<T>& target, Matrix<T>& dy) {
  Matrix<T> diff = y - target;
  T count = T(diff.size());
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
