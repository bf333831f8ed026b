// Max pooling by 2 over time and its inverse (Holden 2016's Ψ and Ψ†).
//   pool:   x (B·T, C) → y (B·T/2, C), y[b,j] = max(x[b,2j], x[b,2j+1]); T even.
//   unpool: h (B·T/2, C) → y (B·T, C). Training places each value in one of
//           its two slots at random (the thesis's inverse pooling); inference
//           puts half in each slot, the expectation, so output is deterministic.
#pragma once
#include <cstdint>
#include <random>
#include <vector>

#include "nn/tensor.h"

namespace strider::nn {

template <typename T>
struct MaxPool2 {
  struct Cache {
    std::vector<uint8_t> slot;  // which of the two inputs won, per output element
  };

  void forward(const Matrix<T>& x, Matrix<T>& y, Cache& cache) const {
    std::vector<uint8_t>& slot = cache.slot;
    const Eigen::Index half = x.rows() / 2, c = x.cols();
    y.resize(half, c);
    slot.resize(size_t(half * c));
    for (Eigen::Index j = 0; j < half; ++j)
      for (Eigen::Index i = 0; i < c; ++i) {
        T a = x(2 * j, i), b = x(2 * j + 1, i);
        bool second = b > a;
        slot[size_t(j * c + i)] = second;
        y(j, i) = second ? b : a;
      }
  }
  void backward(const Matrix<T>& dy, Matrix<T>& dx, const Cache& cache) const {
    const std::vector<uint8_t>& slot = cache.slot;
    const Eigen::Index half = dy.rows(), c = dy.cols();
    dx.setZero(half * 2, c);
    for (Eigen::Index j = 0; j < half; ++j)
      for (Eigen::Index i = 0; i < c; ++i) dx(2 * j + slot[size_t(j * c + i)], i) = dy(j, i);
  }
};

template <typename T>
struct Unpool2 {
  struct Cache {
    std::vector<uint8_t> slot;  // training only: where each value went
    bool sampled = false;
  };

  // rng == nullptr: inference (half in each slot).
  void forward(const Matrix<T>& h, Matrix<T>& y, std::mt19937_64* rng, Cache& cache) const {
    std::vector<uint8_t>& slot = cache.slot;
    bool& sampled = cache.sampled;
    const Eigen::Index half = h.rows(), c = h.cols();
    y.setZero(half * 2, c);
    sampled = rng != nullptr;
    if (!sampled) {
      for (Eigen::Index j = 0; j < half; ++j) {
        y.row(2 * j) = h.row(j) * T(0.5);
        y.row(2 * j + 1) = h.row(j) * T(0.5);
      }
      return;
    }
    slot.resize(size_t(half * c));
    for (Eigen::Index j = 0; j < half; ++j)
      for (Eigen::Index i = 0; i < c; ++i) {
        uint8_t s = uint8_t((*rng)() & 1u);
        slot[size_t(j * c + i)] = s;
        y(2 * j + s, i) = h(j, i);
      }
  }
  void backward(const Matrix<T>& dy, Matrix<T>& dh, const Cache& cache) const {
    const std::vector<uint8_t>& slot = cache.slot;
    const bool sampled = cache.sampled;
    const Eigen::Index half = dy.rows() / 2, c = dy.cols();
    dh.resize(half, c);
    if (!sampled) {
      for (Eigen::Index j = 0; j < half; ++j) dh.row(j) = (dy.row(2 * j) + dy.row(2 * j + 1)) * T(0.5);
      return;
    }
    for (Eigen::Index j = 0; j < half; ++j)
      for (Eigen::Index i = 0; i < c; ++i) dh(j, i) = dy(2 * j + slot[size_t(j * c + i)], i);
  }
};

}  // namespace strider::nn
