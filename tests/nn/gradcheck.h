// Central finite differences in double precision: the independent reference
// every layer's backward is checked against.
#pragma once
#include <functional>
#include <random>

#include "nn/tensor.h"

namespace strider::test {

using MatrixD = nn::Matrix<double>;

// <y, w>: a scalar of a layer's output whose gradient with respect to y is w,
// so a finite difference of it checks the backward pass given dy = w.
inline double project(const MatrixD& y, const MatrixD& w) { return y.cwiseProduct(w).sum(); }

inline MatrixD random_matrix(int rows, int cols, uint64_t seed, double scale = 1.0) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, scale);
  MatrixD m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = n(rng);
  return m;
}

// d(loss)/d(x) numerically, perturbing every element of x in place.
inline MatrixD numeric_gradient(MatrixD& x, const std::function<double()>& loss, double h = 1e-6) {
  MatrixD g(x.rows(), x.cols());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    double keep = x.data()[i];
    x.data()[i] = keep + h;
    double up = loss();
    x.data()[i] = keep - h;
    double down = loss();
    x.data()[i] = keep;
    g.data()[i] = (up - down) / (2 * h);
  }
  return g;
}

inline double relative_error(const MatrixD& a, const MatrixD& b) {
  return (a - b).norm() / std::max(1e-12, a.norm() + b.norm());
}

}  // namespace strider::test
