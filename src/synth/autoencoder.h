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
  // The working state of the passes through one model: its layers' caches
  // and buffers (nn/tensor.h). The model holds only weights, so one loaded
  // model serves many threads, each with its own workspace.
  struct Workspace {
    virtual ~Workspace() = default;
  };

  virtual ~Autoencoder() = default;
  virtual std::string kind() const = 0;       // its registry name (synth/model_registry.h)
  virtual nlohmann::json config() const = 0;  // enough to rebuild the architecture
  virtual void init(uint64_t seed) = 0;
  virtual std::vector<nn::Param<float>*> params() = 0;
  virtual int latent_channels() const = 0;
  virtual int latent_stride() const = 0;  // frames per latent step (ConvAE 2, TAE 1)
  virtual std::unique_ptr<Workspace> make_workspace() const = 0;

  // x (B·T, 73) → z (B·T/stride, latent). rng: training randomness or null.
  virtual void encode(const MatrixF& x, int batch, MatrixF& z, Workspace& ws, std::mt19937_64* rng) const = 0;
  // z → y (B·T, 73).
  virtual void decode(const MatrixF& z, int batch, MatrixF& y, Workspace& ws, std::mt19937_64* rng) const = 0;
  // After decode on `ws`: dy → dz, accumulating the decoder's parameter gradients (training).
  virtual void decode_backward(const MatrixF& dy, int batch, MatrixF& dz, Workspace& ws) = 0;
  // The same dz without touching any gradient: the frozen decoder of
  // mapper training and latent refinement.
  virtual void decode_input_gradient(const MatrixF& dy, int batch, MatrixF& dz, Workspace& ws) const = 0;
  // After encode on `ws`: dz → parameter gradients of the encoder.
  virtual void encode_backward(const MatrixF& dz, int batch, Workspace& ws) = 0;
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
  // Inference: encode then decode (no rng), on a workspace of its own.
  void reconstruct(const MatrixF& x, int batch, MatrixF& y) const {
    std::unique_ptr<Workspace> ws = make_workspace();
    MatrixF z;
    encode(x, batch, z, *ws, nullptr);
    decode(z, batch, y, *ws, nullptr);
  }
};

}  // namespace strider
