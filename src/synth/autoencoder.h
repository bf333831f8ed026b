// The interface both motion autoencoders of the thesis share: normalized
// feature windows x (B·T, 73), rows b·T + t, encode to a latent sequence and
// decode back. Training calls forward then backward; inference passes no rng
// (dropout off, inverse pooling at its expectation), so it is deterministic.
#pragma once
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "nn/tensor.h"

namespace strider {

using MatrixF = nn::Matrix<float>;

class Autoencoder {
 public:
  virtual ~Autoencoder() = default;
  virtual std::string kind() const = 0;           // "convae" | "tae"
  virtual nlohmann::json config() const = 0;      // enough to rebuild the architecture
  virtual void init(uint64_t seed) = 0;
  virtual std::vector<nn::Param<float>*> params() = 0;
  virtual int latent_channels() const = 0;
  virtual int latent_stride() const = 0;          // frames per latent step (ConvAE 2, TAE 1)

  // x (B·T, 73) → z (B·T/stride, latent). rng: training randomness or null.
  virtual void encode(const MatrixF& x, int batch, MatrixF& z, std::mt19937_64* rng) = 0;
  // z → y (B·T, 73).
  virtual void decode(const MatrixF& z, int batch, MatrixF& y, std::mt19937_64* rng) = 0;
  // After decode: dy → dz, accumulating the decoder's parameter gradients.
  virtual void decode_backward(const MatrixF& dy, int batch, MatrixF& dz) = 0;
  // After encode: dz → parameter gradients of the encoder.
  virtual void encode_backward(const MatrixF& dz, int batch) = 0;
  // Adds the model's own regularizer to the gradients; returns its value.
  virtual float regularize() { return 0.f; }

  int64_t parameter_count() {
    int64_t n = 0;
    for (auto* p : params()) n += p->value.size();
    return n;
  }
  void zero_grad() {
    for (auto* p : params()) p->zero_grad();
  }
  void reconstruct(const MatrixF& x, int batch, MatrixF& y) {
    encode(x, batch, z_, nullptr);
    decode(z_, batch, y, nullptr);
  }

 private:
  MatrixF z_;
};

// Builds an untrained model from its config ({"kind": "convae"|"tae", ...});
// errors name `context` and the bad field.
std::unique_ptr<Autoencoder> make_autoencoder(const nlohmann::json& config, const std::string& context);

}  // namespace strider
