// Fully connected layer: y = x·Wᵀ + b.
//   x (N, in), W (out, in), b (1, out), y (N, out)
// backward: dW += dyᵀ·x, db += Σ_rows dy, dx = dy·W. No cache: backward
// takes the forward's x. Its two halves apart: accumulate_grads (the
// parameters) and backward_input (dx), which a batch cut into groups of
// rows runs per group before one accumulate_grads over all of them
// (nn/grad_terms.h).
#pragma once
#include <cmath>
#include <cstdint>
#include <random>

#include "nn/gemm.h"
#include "nn/tensor.h"

namespace strider::nn {

template <typename T>
struct Linear {
  Param<T> weight, bias;

  Linear() = default;
  Linear(const std::string& name, int in, int out) : weight(name + ".weight", out, in), bias(name + ".bias", 1, out) { bias.dims = {out}; }

  // PyTorch's default: U(-1/sqrt(in), 1/sqrt(in)) for weight and bias, from a seeded stream.
  void init(std::mt19937_64& rng) {
    T bound = T(1) / std::sqrt(T(weight.value.cols()));
    std::uniform_real_distribution<double> u(-double(bound), double(bound));
    for (Eigen::Index i = 0; i < weight.value.size(); ++i) weight.value.data()[i] = T(u(rng));
    for (Eigen::Index i = 0; i < bias.value.size(); ++i) bias.value.data()[i] = T(u(rng));
  }

  void forward(const Matrix<T>& x, Matrix<T>& y) const {
    gemm_nt(x, weight.value, y);
    y.rowwise() += bias.value.row(0);
  }

  // Accumulates parameter gradients; writes dx when given.
  void backward(const Matrix<T>& x, const Matrix<T>& dy, Matrix<T>* dx) {
    accumulate_grads(x, dy);
    backward_input(x, dy, dx);
  }
  void accumulate_grads(const Matrix<T>& x, const Matrix<T>& dy) {
    gemm_tn_add(dy, x, weight.grad);
    bias.grad.row(0) += dy.colwise().sum();
  }
  void backward_input(const Matrix<T>&, const Matrix<T>& dy, Matrix<T>* dx) const {
    if (dx) gemm_nn(dy, weight.value, *dx);
  }
};

}  // namespace strider::nn
