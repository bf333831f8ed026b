#include "synth/conv_ae.h"

#include "motion/features.h"
#include "nn/activations.h"
#include "nn/loss.h"

namespace strider {

ModelKind conv_ae_kind() {
  using T = ConfigField::Type;
  const ConvAEConfig d;
  ModelKind k;
  k.name = "convae";
  k.label = "ConvAE";
  k.summary = "the convolutional autoencoder of Holden et al. 2016 (thesis §3.2.1), the baseline";
  k.colour = {0.25f, 0.58f, 0.35f};
  k.baseline = true;
  k.in_default_shot = true;
  k.nonnegative_latent = true;
  k.learning_rate = 1e-3;
  k.refinement_prior = 1;  // 256 channels every 2 frames; 10 skated more on validation
  k.fields = {{"channels", T::Count, d.channels, "hidden channels", 0, 4096},
              {"kernel", T::Count, d.kernel, "temporal filter width", 0, 255},
              {"dropout", T::Number, d.dropout, "input dropout", 0, 0.951},
              {"alpha", T::Number, d.alpha, "L1 weight penalty α (per weight, mean)", 0, 1e6}};
  k.make = [](const nlohmann::json& c) -> std::unique_ptr<Autoencoder> {
    ConvAEConfig cc;
    cc.channels = c["channels"];
    cc.kernel = c["kernel"];
    cc.dropout = c["dropout"];
    cc.alpha = c["alpha"];
    return std::make_unique<ConvAE>(cc);
  };
  return k;
}

ConvAE::ConvAE(ConvAEConfig config) : c_(config), conv_("conv", kFeatures, config.channels, config.kernel) { dropout_.p = c_.dropout; }

nlohmann::json ConvAE::config() const {
  return {{"kind", "convae"}, {"channels", c_.channels}, {"kernel", c_.kernel}, {"dropout", c_.dropout}, {"alpha", c_.alpha}};
}

void ConvAE::init(uint64_t seed) {
  std::mt19937_64 rng(seed);
  conv_.init(rng);
}

void ConvAE::encode(const MatrixF& x, int batch, MatrixF& z, Workspace& ws, std::mt19937_64* rng) const {
  Work& w = static_cast<Work&>(ws);
  dropout_.forward(x, w.xd, rng, w.dropout);
  conv_.forward(w.xd, batch, w.conv_out, w.conv);
  pool_.forward(w.conv_out, w.pooled, w.pool);
  nn::relu_forward(w.pooled, z);
}

void ConvAE::decode(const MatrixF& z, int batch, MatrixF& y, Workspace& ws, std::mt19937_64* rng) const {
  Work& w = static_cast<Work&>(ws);
  unpool_.forward(z, w.unpooled, rng, w.unpool);
  w.unpooled.rowwise() -= conv_.bias.value.row(0);
  conv_.transpose_forward(w.unpooled, batch, y, w.deconv);
}

void ConvAE::decode_backward(const MatrixF& dy, int batch, MatrixF& dz, Workspace& ws) {
  Work& w = static_cast<Work&>(ws);
  conv_.transpose_backward(w.unpooled, dy, batch, &w.du, w.deconv);
  conv_.bias.grad.row(0) -= w.du.colwise().sum();
  unpool_.backward(w.du, dz, w.unpool);
}

void ConvAE::decode_input_gradient(const MatrixF& dy, int batch, MatrixF& dz, Workspace& ws) const {
  Work& w = static_cast<Work&>(ws);
  conv_.transpose_backward_input(w.unpooled, dy, batch, &w.du, w.deconv);
  unpool_.backward(w.du, dz, w.unpool);
}

void ConvAE::encode_backward(const MatrixF& dz, int batch, Workspace& ws) {
  Work& w = static_cast<Work&>(ws);
  nn::relu_backward(w.pooled, dz, w.dpool);
  pool_.backward(w.dpool, w.dconv, w.pool);
  conv_.backward(w.dconv, batch, nullptr, w.conv);
}

float ConvAE::regularize() {
  if (c_.alpha <= 0) return 0.f;
  // α times the mean absolute weight (Holden 2016's code), so α does not
  // scale with the layer size; docs/models.md states the choice.
  const float per_weight = float(c_.alpha / double(conv_.weight.value.size()));
  return nn::l1_penalty(conv_.weight, per_weight);
}

}  // namespace strider
