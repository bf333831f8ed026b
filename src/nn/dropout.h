// Inverted dropout: in training each element is zeroed with probability p and
// the survivors scaled by 1/(1−p); at inference it is the identity. The mask
// comes from the caller's seeded stream, so a run repeats exactly.
#pragma once
#include <random>

#include "nn/tensor.h"

namespace strider::nn {

template <typename T>
struct Dropout {
  double p = 0;
  struct Cache {
    Matrix<T> mask;  // 0 or 1/(1−p), empty at inference
  };

  void forward(const Matrix<T>& x, Matrix<T>& y, std::mt19937_64* rng, Cache& c) const {
    Matrix<T>& mask = c.mask;
    if (!rng || p <= 0) {
      mask.resize(0, 0);
      y = x;
      return;
    }
    mask.resize(x.rows(), x.cols());
    const T keep = T(1.0 / (1.0 - p));
    // 24-bit uniforms from the 64-bit stream; fixed order, so deterministic.
    const uint64_t threshold = uint64_t(p * double(1u << 24));
    for (Eigen::Index i = 0; i < mask.size(); ++i) mask.data()[i] = (((*rng)() >> 40) >= threshold) ? keep : T(0);
    y = x.cwiseProduct(mask);
  }
  void backward(const Matrix<T>& dy, Matrix<T>& dx, const Cache& c) const {
    if (c.mask.size() == 0)
      dx = dy;
    else
      dx = dy.cwiseProduct(c.mask);
  }
};

}  // namespace strider::nn
