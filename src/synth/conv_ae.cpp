#include "synth/conv_ae.h"

#include "motion/features.h"
#include "nn/activations.h"
#include "nn/loss.h"

namespace strider {

ConvAE::ConvAE(ConvAEConfig config) : c_(config), conv_("conv", kFeatures, config.channels, config.kernel) {
  dropout_.p = c_.dropout;
}

nlohmann::json ConvAE::config() const {
  return {{"kind", "convae"}, {"channels", c_.channels}, {"kernel", c_.kernel}, {"dropout", c_.dropout}, {"alpha", c_.alpha}};
}

void ConvAE::init(uint64_t seed) {
  std::mt19937_64 rng(seed);
  conv_.init(rng);
}

void ConvAE::encode(const MatrixF& x, int batch, MatrixF& z, std::mt19937_64* rng) {
  dropout_.forward(x, xd_, rng);
  conv_.forward(xd_, batch, conv_out_);
  pool_.forward(conv_out_, pooled_);
  nn::relu_forward(pooled_, z);
}

void ConvAE::decode(const MatrixF& z, int batch, MatrixF& y, std::mt19937_64* rng) {
  unpool_.forward(z, unpooled_, rng);
  unpooled_.rowwise() -= conv_.bias.value.row(0);
  conv_.transpose_forward(unpooled_, batch, y);
}

void ConvAE::decode_backward(const MatrixF& dy, int batch, MatrixF& dz) {
  conv_.transpose_backward(unpooled_, dy, batch, &du_);
  conv_.bias.grad.row(0) -= du_.colwise().sum();
  unpool_.backward(du_, dz);
}

void ConvAE::encode_backward(const MatrixF& dz, int batch) {
  nn::relu_backward(pooled_, dz, dpool_);
  pool_.backward(dpool_, dconv_);
  conv_.backward(dconv_, batch, nullptr);
}

float ConvAE::regularize() {
  if (c_.alpha <= 0) return 0.f;
  // α times the mean absolute weight (Holden 2016's code), so α does not
  // scale with the layer size; docs/models.md states the choice.
  const float per_weight = float(c_.alpha / double(conv_.weight.value.size()));
  return nn::l1_penalty(conv_.weight, per_weight);
}

}  // namespace strider
