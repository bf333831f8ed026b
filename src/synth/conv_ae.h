// The convolutional autoencoder of Holden et al. 2016 (thesis §3.2.1, eq. 3.1–3.3):
//   Φ(X)  = ReLU(Ψ(X ∗ W₀ + b₀))              Conv1d 73→256, width 25, max-pool 2
//   Φ†(H) = (Ψ†(H) − b₀) ∗ W̃₀                 inverse pool, bias subtraction, tied weights
// W̃₀ is W₀ reflected in time and transposed, i.e. the adjoint of the encoder's
// convolution. Training: dropout on the input, random inverse pooling, and the
// L1 penalty α‖θ‖₁ on the weights (eq. 3.3).
#pragma once
#include "nn/conv1d.h"
#include "nn/dropout.h"
#include "nn/pool.h"
#include "synth/autoencoder.h"
#include "synth/model_registry.h"

namespace strider {

struct ConvAEConfig {
  int channels = 256, kernel = 25;
  double dropout = 0.2, alpha = 0.0006;
};

ModelKind conv_ae_kind();  // its registry descriptor (model_registry.h)

class ConvAE : public Autoencoder {
 public:
  explicit ConvAE(ConvAEConfig config);
  std::string kind() const override { return "convae"; }
  nlohmann::json config() const override;
  void init(uint64_t seed) override;
  std::vector<nn::Param<float>*> params() override { return {&conv_.weight, &conv_.bias}; }
  int latent_channels() const override { return c_.channels; }
  int latent_stride() const override { return 2; }
  std::unique_ptr<Workspace> make_workspace() const override { return std::make_unique<Work>(); }
  void encode(const MatrixF& x, int batch, MatrixF& z, Workspace& ws, std::mt19937_64* rng) const override;
  void decode(const MatrixF& z, int batch, MatrixF& y, Workspace& ws, std::mt19937_64* rng) const override;
  void decode_backward(const MatrixF& dy, int batch, MatrixF& dz, Workspace& ws) override;
  void decode_input_gradient(const MatrixF& dy, int batch, MatrixF& dz, Workspace& ws) const override;
  void encode_backward(const MatrixF& dz, int batch, Workspace& ws) override;
  float regularize() override;

 private:
  struct Work : Workspace {
    nn::Dropout<float>::Cache dropout;
    nn::Conv1d<float>::Cache conv, deconv;  // the encoder's and the tied decoder's
    nn::MaxPool2<float>::Cache pool;
    nn::Unpool2<float>::Cache unpool;
    MatrixF xd, conv_out, pooled, unpooled, dpool, dconv, du;
  };
  ConvAEConfig c_;
  nn::Conv1d<float> conv_;
  nn::Dropout<float> dropout_;
  nn::MaxPool2<float> pool_;
  nn::Unpool2<float> unpool_;
};

}  // namespace strider
