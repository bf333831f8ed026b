#include "synth/transformer_ae.h"

#include <numeric>

#include "core/check.h"
#include "core/parallel.h"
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

// Groups of whole windows whose rows are a whole number of the products'
// 32-row blocks (the last group: any number, as the batch's last block),
// each product over a group at least the size that nn/gemm.h
// cuts into blocks: every product of a group then cuts its rows where the
// whole batch's product would, and the per-row and per-window work is the
// same, so a grouped pass gives the ungrouped one's bits (nn/grad_terms.h;
// tests/synth/test_models.cpp). Two windows of 240 frames: 480 rows.
TransformerAE::Groups TransformerAE::Stack::plan_groups(int batch, int time, bool grouped) const {
  // One thread gains nothing from groups and would pay for stacking the
  // gradient terms' rows.
  if (!grouped || thread_count() == 1) return {1, batch, time};
  double smallest = double(in.weight.value.size());  // multiply-adds per row of the thinnest product
  smallest = std::min(smallest, double(out.weight.value.size()));
  for (const auto& l : layers)
    for (const nn::Linear<float>* p : {&l.fc1, &l.fc2, &l.attn.qkv, &l.attn.proj}) smallest = std::min(smallest, double(p->weight.value.size()));
  const int step = int(nn::kGemmRows / std::gcd(long(time), nn::kGemmRows));
  int windows = step;
  while (windows < batch && double(windows) * time * smallest < nn::kGemmSerialFlops) windows += step;
  if (windows >= batch) return {1, batch, time};
  return {batch / windows, windows, time};  // the last group also takes the rest: none is smaller
}

namespace {

// f(group, its first row, its rows, its windows), one task per group.
template <class Groups, class F>
void for_each_group(const Groups& g, int batch, F&& f) {
  parallel_for(g.count, 1, [&](long k, long) {
    const int first = int(k) * g.windows, windows = k + 1 == g.count ? batch - first : g.windows;
    f(size_t(k), Eigen::Index(first) * g.time, Eigen::Index(windows) * g.time, windows);
  });
}

}  // namespace

void TransformerAE::Stack::forward(const MatrixF& x, const Groups& g, int batch, MatrixF& y, std::vector<Cache>& caches) const {
  caches.resize(size_t(g.count));
  y.resize(x.rows(), out.weight.value.rows());
  for_each_group(g, batch, [&](size_t k, Eigen::Index row0, Eigen::Index rows, int windows) {
    Cache& c = caches[k];
    c.x_in = x.middleRows(row0, rows);
    in.forward(c.x_in, c.projected);
    c.acts.resize(layers.size() + 1);
    c.layers.resize(layers.size());
    pos.forward(c.projected, windows, c.acts[0]);
    for (size_t i = 0; i < layers.size(); ++i) layers[i].forward(c.acts[i], windows, c.acts[i + 1], c.layers[i]);
    norm.forward(c.acts.back(), c.normed, c.norm);
    out.forward(c.normed, c.y);
    y.middleRows(row0, rows) = c.y;
  });
}

// Backward over one group's rows, c.dy set: through a mutable stack each
// part's parameter half right after its input half (one group: the rows are
// still in the CPU's caches; held to the end, `strider --threads 1 train
// tae` took about 3% longer), through a const one the input halves only.
template <class Self>
void TransformerAE::Stack::backward_rows(Self& self, int windows, MatrixF* dx, Cache& c) {
  nn::backward_through(self.out, c.normed, c.dy, &c.dnormed);
  c.grads.resize(self.layers.size() + 1);
  nn::backward_through(self.norm, c.dnormed, c.grads.back(), c.norm);
  for (size_t i = self.layers.size(); i-- > 0;)
    nn::backward_through(self.layers[i], c.acts[i], c.grads[i + 1], windows, c.grads[i], c.layers[i]);
  nn::backward_through(self.pos, c.grads[0], windows);  // positions add: d projected = grads[0]
  nn::backward_through(self.in, c.x_in, c.grads[0], dx);
}

// The input half of backward, group by group; each group's cache keeps the
// gradients its parameter half takes (grad_terms).
void TransformerAE::Stack::backward_input(const MatrixF& dy, const Groups& g, int batch, MatrixF* dx, std::vector<Cache>& caches) const {
  STRIDER_CHECK(caches.size() == size_t(g.count) && dy.rows() == Eigen::Index(batch) * g.time,
                "a transformer backward follows a forward over the same batch");
  if (dx) dx->resize(dy.rows(), in.weight.value.cols());
  for_each_group(g, batch, [&](size_t k, Eigen::Index row0, Eigen::Index rows, int windows) {
    Cache& c = caches[k];
    c.dy = dy.middleRows(row0, rows);
    backward_rows(*this, windows, dx ? &c.dx : nullptr, c);
    if (dx) dx->middleRows(row0, rows) = c.dx;
  });
}

// Training's backward: one group's parameter halves as they come, more
// groups' over all their rows at the end.
void TransformerAE::Stack::backward(const MatrixF& dy, const Groups& g, int batch, MatrixF* dx, std::vector<Cache>& caches,
                                    std::vector<MatrixF>& stacked) {
  if (g.count > 1) {
    backward_input(dy, g, batch, dx, caches);
    std::vector<std::vector<nn::GradTerm<float>>> terms;
    for (Cache& c : caches) terms.push_back(grad_terms(c));
    return nn::accumulate_grad_terms(terms, batch, stacked);
  }
  STRIDER_CHECK(caches.size() == 1 && dy.rows() == Eigen::Index(batch) * g.time, "a transformer backward follows a forward over the same batch");
  caches[0].dy = dy;
  backward_rows(*this, batch, dx, caches[0]);
}

std::vector<nn::GradTerm<float>> TransformerAE::Stack::grad_terms(Cache& c) {
  std::vector<nn::GradTerm<float>> t = {nn::grad_term(out, &c.normed, &c.dy), nn::grad_term(norm, &c.norm.xhat, &c.dnormed)};
  for (size_t i = layers.size(); i-- > 0;)
    for (nn::GradTerm<float>& l : layers[i].grad_terms(c.acts[i], c.grads[i + 1], c.layers[i])) t.push_back(std::move(l));
  if (pos.learned) t.push_back({[this](const MatrixF&, const MatrixF& dy, int batch) { pos.accumulate_grads(dy, batch); }, nullptr, &c.grads[0]});
  t.push_back(nn::grad_term(in, &c.x_in, &c.grads[0]));
  return t;
}

int TransformerAE::task_groups(int batch, int time) const {
  return std::min(enc_.plan_groups(batch, time, grouped_).count, dec_.plan_groups(batch, time, grouped_).count);
}

std::unique_ptr<Autoencoder::Workspace> TransformerAE::make_workspace() const { return std::make_unique<Work>(); }

void TransformerAE::encode(const MatrixF& x, int batch, MatrixF& z, Workspace& ws, std::mt19937_64*) const {
  Work& w = static_cast<Work&>(ws);
  w.enc_groups = enc_.plan_groups(batch, int(x.rows()) / batch, grouped_);
  enc_.forward(x, w.enc_groups, batch, z, w.enc);
}
void TransformerAE::decode(const MatrixF& z, int batch, MatrixF& y, Workspace& ws, std::mt19937_64*) const {
  Work& w = static_cast<Work&>(ws);
  w.dec_groups = dec_.plan_groups(batch, int(z.rows()) / batch, grouped_);
  dec_.forward(z, w.dec_groups, batch, y, w.dec);
}
void TransformerAE::decode_backward(const MatrixF& dy, int batch, MatrixF& dz, Workspace& ws) {
  Work& w = static_cast<Work&>(ws);
  dec_.backward(dy, w.dec_groups, batch, &dz, w.dec, w.stacked);
}
void TransformerAE::decode_input_gradient(const MatrixF& dy, int batch, MatrixF& dz, Workspace& ws) const {
  Work& w = static_cast<Work&>(ws);
  dec_.backward_input(dy, w.dec_groups, batch, &dz, w.dec);
}
void TransformerAE::encode_backward(const MatrixF& dz, int batch, Workspace& ws) {
  Work& w = static_cast<Work&>(ws);
  enc_.backward(dz, w.enc_groups, batch, nullptr, w.enc, w.stacked);
}

}  // namespace strider
