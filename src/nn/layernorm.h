// Layer normalization over the feature axis (Ba et al. 2016), PyTorch eps 1e-5.
//   x (N, C), γ β (1, C):  y = γ ⊙ (x − μ)/σ + β,  σ = sqrt(var + eps) per row
// backward, with x̂ = (x − μ)/σ and g = dy ⊙ γ:
//   dγ += Σ dy ⊙ x̂,  dβ += Σ dy,  dx = (g − mean(g) − x̂ · mean(g ⊙ x̂)) / σ
#pragma once
#include <cmath>

#include "core/parallel.h"
#include "nn/tensor.h"

namespace strider::nn {

template <typename T>
struct LayerNorm {
  Param<T> gamma, beta;
  T eps = T(1e-5);
  struct Cache {
    Matrix<T> xhat;  // (N, C)
    Vector<T> rstd;  // (N), stored as a row
  };

  LayerNorm() = default;
  LayerNorm(const std::string& name, int channels) : gamma(name + ".weight", 1, channels), beta(name + ".bias", 1, channels) {
    gamma.value.setOnes();
    gamma.dims = beta.dims = {channels};
  }

  void forward(const Matrix<T>& x, Matrix<T>& y, Cache& cache) const {
    const Eigen::Index n = x.rows(), c = x.cols();
    Matrix<T>& xhat = cache.xhat;
    Vector<T>& rstd = cache.rstd;
    xhat.resize(n, c);
    rstd.resize(n);
    y.resize(n, c);
    parallel_for(
        long(n), kRowGrain,
        [&](long r0, long r1) {
          for (Eigen::Index r = r0; r < r1; ++r) {
            T mean = x.row(r).mean();
            T var = (x.row(r).array() - mean).square().mean();
            T rs = T(1) / std::sqrt(var + eps);
            rstd[r] = rs;
            xhat.row(r) = (x.row(r).array() - mean) * rs;
            y.row(r) = xhat.row(r).cwiseProduct(gamma.value.row(0)) + beta.value.row(0);
          }
        },
        Chunks::Short);
  }
  void backward(const Matrix<T>& dy, Matrix<T>& dx, const Cache& cache) {
    accumulate_grads(cache.xhat, dy);
    backward_input(dy, dx, cache);
  }
  // The parameter half, over the forward's x̂ (its cache) and dy.
  void accumulate_grads(const Matrix<T>& xhat, const Matrix<T>& dy) {
    gamma.grad.row(0) += dy.cwiseProduct(xhat).colwise().sum();
    beta.grad.row(0) += dy.colwise().sum();
  }
  void backward_input(const Matrix<T>& dy, Matrix<T>& dx, const Cache& cache) const {
    const Matrix<T>& xhat = cache.xhat;
    const Vector<T>& rstd = cache.rstd;
    const Eigen::Index n = dy.rows(), c = dy.cols();
    dx.resize(n, c);
    parallel_for(
        long(n), kRowGrain,
        [&](long r0, long r1) {
          for (Eigen::Index r = r0; r < r1; ++r) {
            auto g = (dy.row(r).cwiseProduct(gamma.value.row(0))).array();
            T mg = g.mean(), mgx = (g * xhat.row(r).array()).mean();
            dx.row(r) = (g - mg - xhat.row(r).array() * mgx) * rstd[r];
          }
        },
        Chunks::Short);
  }
};

}  // namespace strider::nn
