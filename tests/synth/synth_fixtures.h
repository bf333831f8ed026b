// Inputs the model tests share.
#pragma once
#include <random>

#include "motion/features.h"
#include "synth/autoencoder.h"

namespace strider::test {

// (rows, 73) standard normal values, one stream per seed.
inline MatrixF noise_features(int rows, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> n(0.f, 1.f);
  MatrixF x(rows, kFeatures);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = n(rng);
  return x;
}

}  // namespace strider::test
