#include "synth/transformer_ae.h"

#include "motion/features.h"

namespace strider {

namespace {

void build_stack(const std::string& name, int in, int out, const TransformerAEConfig& c, int layers, bool attention,
                 nn::Linear<float>& lin_in, nn::Linear<float>& lin_out, nn::PositionalEncoding<float>& pos,
                 std::vector<nn::EncoderLayer<float>>& stack, nn::LayerNorm<float>& norm) {
  lin_in = nn::Linear<float>(name + ".in", in, c.dim);
  lin_out = nn::Linear<float>(name + ".out", c.dim, out);
  pos = nn::PositionalEncoding<float>(name + ".pos", c.max_time, c.dim, c.learned_positions);
  stack.clear();
  for (int i = 0; i < layers; ++i)
    stack.emplace_back(name + ".layers." + std::to_string(i), c.dim, c.heads, c.ff, attention);
  norm = nn::LayerNorm<float>(name + ".norm", c.dim);
}

}  // namespace

TransformerAE::TransformerAE(TransformerAEConfig config) : c_(config) {
  build_stack("encoder", kFeatures, c_.latent, c_, c_.encoder_layers, c_.encoder_attention, enc_.in, enc_.out, enc_.pos,
              enc_.layers, enc_.norm);
  build_stack("decoder", c_.latent, kFeatures, c_, c_.decoder_layers, true, dec_.in, dec_.out, dec_.pos, dec_.layers,
              dec_.norm);
}

nlohmann::json TransformerAE::config() const {
  return {{"kind", "tae"},
          {"dim", c_.dim},
          {"heads", c_.heads},
          {"ff", c_.ff},
          {"encoder_layers", c_.encoder_layers},
          {"decoder_layers", c_.decoder_layers},
          {"latent", c_.latent},
          {"max_time", c_.max_time},
          {"positions", c_.learned_positions ? "learned" : "sinusoidal"},
          {"encoder_attention", c_.encoder_attention}};
}

void TransformerAE::init(uint64_t seed) {
  std::mt19937_64 rng(seed);
  for (Stack* s : {&enc_, &dec_}) {
    s->in.init(rng);
    s->pos.init(rng);
    for (auto& l : s->layers) l.init(rng);
    s->out.init(rng);
  }
}

std::vector<nn::Param<float>*> TransformerAE::params() {
  std::vector<nn::Param<float>*> p;
  enc_.params(p);
  dec_.params(p);
  return p;
}

void TransformerAE::Stack::params(std::vector<nn::Param<float>*>& p) {
  p.insert(p.end(), {&in.weight, &in.bias});
  if (pos.learned) p.push_back(&pos.table);
  for (auto& l : layers) l.params(p);
  p.insert(p.end(), {&norm.gamma, &norm.beta, &out.weight, &out.bias});
}

void TransformerAE::Stack::forward(const MatrixF& x, int batch, MatrixF& y) {
  x_in = x;
  in.forward(x, projected);
  acts.resize(layers.size() + 1);
  pos.forward(projected, batch, acts[0]);
  for (size_t i = 0; i < layers.size(); ++i) layers[i].forward(acts[i], batch, acts[i + 1]);
  norm.forward(acts.back(), normed);
  out.forward(normed, y);
}

void TransformerAE::Stack::backward(const MatrixF& dy, int batch, MatrixF* dx) {
  out.backward(normed, dy, &grad_a);
  norm.backward(grad_a, grad_b);
  for (size_t i = layers.size(); i-- > 0;) {
    layers[i].backward(acts[i], grad_b, batch, grad_a);
    std::swap(grad_a, grad_b);
  }
  pos.backward(grad_b, batch);
  in.backward(x_in, grad_b, dx);
}

void TransformerAE::encode(const MatrixF& x, int batch, MatrixF& z, std::mt19937_64*) { enc_.forward(x, batch, z); }
void TransformerAE::decode(const MatrixF& z, int batch, MatrixF& y, std::mt19937_64*) { dec_.forward(z, batch, y); }
void TransformerAE::decode_backward(const MatrixF& dy, int batch, MatrixF& dz) { dec_.backward(dy, batch, &dz); }
void TransformerAE::encode_backward(const MatrixF& dz, int batch) { enc_.backward(dz, batch, nullptr); }

}  // namespace strider
