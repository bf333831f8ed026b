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
  for (int i = 0; i < layers; ++i) stack.emplace_back(name + ".layers." + std::to_string(i), c.dim, c.heads, c.ff, attention);
  norm = nn::LayerNorm<float>(name + ".norm", c.dim);
}

}  // namespace

std::vector<ConfigField> transformer_ae_fields() {
  using T = ConfigField::Type;
  const TransformerAEConfig d;
  return {{"dim", T::Count, d.dim, "model width d", 0, 4096},
          {"heads", T::Count, d.heads, "attention heads, d a multiple of them", 0, 64},
          {"ff", T::Count, d.ff, "feed-forward hidden width", 0, 16384},
          {"encoder_layers", T::Count, d.encoder_layers, "encoder layers", 0, 64},
          {"decoder_layers", T::Count, d.decoder_layers, "decoder layers", 0, 64},
          {"latent", T::Count, d.latent, "per-frame latent size", 0, 4096},
          {"max_time", T::Count, d.max_time, "longest window, frames (positions are learned up to it)", 0, 10000},
          {"positions", T::Choice, "learned", "positional encoding", 0, 0, {"learned", "sinusoidal"}},
          {"encoder_attention", T::Flag, true, "self-attention in the encoder (off is the §4.3.3 ablation, also kind ffae)"}};
}

TransformerAEConfig transformer_ae_config(const nlohmann::json& c) {
  TransformerAEConfig t;
  t.dim = c["dim"];
  t.heads = c["heads"];
  t.ff = c["ff"];
  t.encoder_layers = c["encoder_layers"];
  t.decoder_layers = c["decoder_layers"];
  t.latent = c["latent"];
  t.max_time = c["max_time"];
  t.learned_positions = c["positions"] == "learned";
  t.encoder_attention = c.value("encoder_attention", false);
  return t;
}

void check_transformer_ae_config(const nlohmann::json& c, const FieldWhere& where) {
  if (c["dim"].get<int>() % c["heads"].get<int>() != 0) fail(where("heads"), "dim must be a multiple of heads");
}

ModelKind transformer_ae_kind() {
  ModelKind k;
  k.name = "tae";
  k.label = "TransformerAE";
  k.summary = "the thesis's transformer autoencoder (§3.2.2): pre-LN encoder and decoder, per-frame latent";
  k.colour = {0.80f, 0.45f, 0.22f};
  k.in_default_shot = true;
  k.learning_rate = 5e-4;
  k.fields = transformer_ae_fields();
  k.check = check_transformer_ae_config;
  k.make = [](const nlohmann::json& c) -> std::unique_ptr<Autoencoder> {
    return std::make_unique<TransformerAE>(transformer_ae_config(c));
  };
  return k;
}

TransformerAE::TransformerAE(TransformerAEConfig config) : c_(config) {
  build_stack("encoder", kFeatures, c_.latent, c_, c_.encoder_layers, c_.encoder_attention, enc_.in, enc_.out, enc_.pos, enc_.layers,
              enc_.norm);
  build_stack("decoder", c_.latent, kFeatures, c_, c_.decoder_layers, true, dec_.in, dec_.out, dec_.pos, dec_.layers, dec_.norm);
}

nlohmann::json TransformerAE::config() const {
  return {{"kind", kind()},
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

void TransformerAE::Stack::forward(const MatrixF& x, int batch, MatrixF& y, Cache& c) const {
  c.x_in = x;
  in.forward(x, c.projected);
  c.acts.resize(layers.size() + 1);
  c.layers.resize(layers.size());
  pos.forward(c.projected, batch, c.acts[0]);
  for (size_t i = 0; i < layers.size(); ++i) layers[i].forward(c.acts[i], batch, c.acts[i + 1], c.layers[i]);
  norm.forward(c.acts.back(), c.normed, c.norm);
  out.forward(c.normed, y);
}

// Through a mutable stack (training) with parameter gradients, through a
// const one (the frozen decoder) with the input gradient only.
template <class Self>
void TransformerAE::Stack::backward(Self& self, const MatrixF& dy, int batch, MatrixF* dx, Cache& c) {
  nn::backward_through(self.out, c.normed, dy, &c.grad_a);
  nn::backward_through(self.norm, c.grad_a, c.grad_b, c.norm);
  for (size_t i = self.layers.size(); i-- > 0;) {
    nn::backward_through(self.layers[i], c.acts[i], c.grad_b, batch, c.grad_a, c.layers[i]);
    std::swap(c.grad_a, c.grad_b);
  }
  nn::backward_through(self.pos, c.grad_b, batch);
  nn::backward_through(self.in, c.x_in, c.grad_b, dx);
}

std::unique_ptr<Autoencoder::Workspace> TransformerAE::make_workspace() const { return std::make_unique<Work>(); }

void TransformerAE::encode(const MatrixF& x, int batch, MatrixF& z, Workspace& ws, std::mt19937_64*) const {
  enc_.forward(x, batch, z, static_cast<Work&>(ws).enc);
}
void TransformerAE::decode(const MatrixF& z, int batch, MatrixF& y, Workspace& ws, std::mt19937_64*) const {
  dec_.forward(z, batch, y, static_cast<Work&>(ws).dec);
}
void TransformerAE::decode_backward(const MatrixF& dy, int batch, MatrixF& dz, Workspace& ws) {
  Stack::backward(dec_, dy, batch, &dz, static_cast<Work&>(ws).dec);
}
void TransformerAE::decode_input_gradient(const MatrixF& dy, int batch, MatrixF& dz, Workspace& ws) const {
  Stack::backward(dec_, dy, batch, &dz, static_cast<Work&>(ws).dec);
}
void TransformerAE::encode_backward(const MatrixF& dz, int batch, Workspace& ws) {
  Stack::backward(enc_, dz, batch, nullptr, static_cast<Work&>(ws).enc);
}

}  // namespace strider
