// Elementwise activations, forward and backward over plain buffers (any shape).
//   ReLU: y = max(0, x),          dx = dy · [x > 0]
//   GELU (exact, PyTorch's default): y = x·Φ(x), dx = dy · (Φ(x) + x·φ(x))
#pragma once
#include <unsupported/Eigen/SpecialFunctions>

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

// Eigen's array erf is vectorized for float (within 3e-7 of std::erf, and
// 15–50× faster, which is most of a transformer layer's non-GEMM time).
template <typename T>
void gelu_forward(const Matrix<T>& x, Matrix<T>& y) {
  const T inv_sqrt2 = T(0.70710678118654752440);
  y.resize(x.rows(), x.cols());
  y.array() = T(0.5) * x.array() * (T(1) + (x.array() * inv_sqrt2).erf());
}

template <typename T>
void gelu_backward(const Matrix<T>& x, const Matrix<T>& dy, Matrix<T>& dx) {
  const T inv_sqrt2 = T(0.70710678118654752440), inv_sqrt2pi = T(0.39894228040143267794);
  dx.resize(x.rows(), x.cols());
  dx.array() = (T(0.5) * (T(1) + (x.array() * inv_sqrt2).erf()) +
                x.array() * inv_sqrt2pi * (T(-0.5) * x.array().square()).exp()) *
               dy.array();
}

}  // namespace strider::nn
