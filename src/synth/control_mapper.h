// ControlMapper (thesis §3.3.3, eq. 3.6–3.8): an MLP from the control signal
// and the foot contacts to the latent sequence of a frozen, pretrained
// autoencoder, so the decoder turns control into motion.
//   input per latent step s: the normalized features [66:73] (sideways,
//     forward, yaw rate, 4 contacts) of the `stride` frames that step covers
//     plus `context` frames on each side (clamped at the sequence ends),
//     flattened: (stride + 2·context) · 7 values
//   h₁ = ReLU(W₁x + b₁) 512,  h₂ = ReLU(W₂h₁ + b₂) 256,  h₃ = ReLU(W₃h₂ + b₃) 128,
//   z = W₄h₃ + b₄ (latent; ReLU'd for the ConvAE, whose latent is non-negative)
//   then a fixed Gaussian low-pass over time (σ = latent_sigma frames, edges
//   clamped), in training and synthesis alike: the per-frame MLP alone
//   jitters from frame to frame, and the decoder passes that on
//   (docs/synthesis.md measures it). Synthesis narrows it on runs with a
//   σ per step (synth/latent_lowpass.h).
// The mapper is local in time, so a sequence of any length maps in one call;
// only the decoder works in 240-frame windows (synth/synthesize.h).
#pragma once
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "nn/linear.h"
#include "synth/autoencoder.h"

namespace strider {

constexpr int kMapperChannels = 7;  // features [66:73]
constexpr int kMapperFirstChannel = 66;

struct ControlMapperConfig {
  int latent = 64, stride = 1, context = 12;
  std::vector<int> hidden{512, 256, 128};
  bool relu_output = false;
  double latent_sigma = 0;  // frames; 0: no low-pass
  int frames() const { return stride + 2 * context; }
  int inputs() const { return kMapperChannels * frames(); }
};

// The mapper shape that fits an autoencoder (its latent size and stride).
ControlMapperConfig mapper_config_for(const Autoencoder& model, int context = 12);

class ControlMapper {
 public:
  explicit ControlMapper(ControlMapperConfig config);
  void init(uint64_t seed);
  const ControlMapperConfig& config() const { return c_; }
  nlohmann::json config_json() const;
  std::vector<nn::Param<float>*> params();

  // The working state of one pass (the mapper itself holds only weights).
  struct Work {
    std::vector<MatrixF> acts;  // acts[0] = gathered input, acts[i] = input of layer i
    std::vector<MatrixF> pre;   // pre-activations of each layer
    MatrixF grad, grad_in, raw;  // raw: the output before the low-pass (when there is one)
    std::vector<double> step_sigma;  // the per-step σ forward was given (empty: latent_sigma)
    int batch = 1;
  };

  // x (B·T, 7) normalized control + contacts, T a multiple of the stride →
  // z (B·T/stride, latent). `step_sigma` (one sequence, one σ per latent
  // step, in steps) replaces the trained latent_sigma / stride, as synthesis
  // narrows it on runs (synth/latent_lowpass.h); the mapper must have a
  // low-pass.
  void forward(const MatrixF& x, int batch, MatrixF& z, Work& w, const std::vector<double>* step_sigma = nullptr) const;
  // After forward on `w`: dz → parameter gradients.
  void backward(const MatrixF& dz, Work& w);

 private:
  ControlMapperConfig c_;
  std::vector<nn::Linear<float>> layers_;
};

// Copies the mapper's input channels [66:73] out of normalized feature rows,
// saturating the three control channels at ±kMapperControlLimit standard
// deviations (NaN becomes the mean). The limit covers the training range
// (docs/synthesis.md measures it); beyond it the mapper has never seen
// anything, and a 40 m/s request would otherwise send it far outside.
constexpr float kMapperControlLimit = 5.0f;
MatrixF mapper_inputs(const MatrixF& normalized_features);

}  // namespace strider
