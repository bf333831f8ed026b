// Elementwise activations, forward and backward over plain buffers (any shape).
//   ReLU: y = max(0, x),          dx = dy · [x > 0]
//   GELU (exact, PyTorch's default): y = x·Φ(x), dx = dy · (Φ(x) + x·φ(x))
#pragma once
#include <cmath>

#include "nn/tensor.h"

namespace strider::nn {

template <typename T>
void relu_forward(const Matrix<T>& x, Matrix<T>& y) {
  y = x.cwiseMax(T(0));
}

template <typename T>
void relu_backward(const Matrix<T>& x, const Matrix<T>& dy, Matrix<T>& dx) {
  dx = (x.array() > T(0)).select(dy, T(0));
}

template <typename T>
void gelu_forward(const Matrix<T>& x, Matrix<T>& y) {
  const T inv_sqrt2 = T(0.70710678118654752440);
  y = x.unaryExpr([&](T v) { return T(0.5) * v * (T(1) + std::erf(v * inv_sqrt2)); });
}

template <typename T>
void gelu_backward(const Matrix<T>& x, const Matrix<T>& dy, Matrix<T>& dx) {
  const T inv_sqrt2 = T(0.70710678118654752440), inv_sqrt2pi = T(0.39894228040143267794);
  dx = x.unaryExpr([&](T v) {
         T cdf = T(0.5) * (T(1) + std::erf(v * inv_sqrt2));
         return cdf + v * inv_sqrt2pi * std::exp(T(-0.5) * v * v);
       }).cwiseProduct(dy);
}

}  // namespace strider::nn
