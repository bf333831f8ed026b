// The transformer autoencoder of the thesis (§3.2.2), pre-LN:
//   encoder: x (B·T, 73) → Linear 73→d → + positional → N_enc layers → LN → Linear d→latent = z
//   decoder: z → Linear latent→d → + positional (its own) → N_dec layers → LN → Linear d→73
// The bottleneck is per frame (latent_stride 1). Positional encodings are
// learned by default, sinusoidal as the Table 3.3 ablation; `encoder_attention
// = false` turns the encoder into per-frame feed-forward blocks (§4.3.3).
#pragma once
#include <vector>

#include "nn/grad_terms.h"
#include "nn/linear.h"
#include "nn/positional.h"
#include "nn/transformer.h"
#include "synth/autoencoder.h"
#include "synth/model_registry.h"

namespace strider {

struct TransformerAEConfig {
  int dim = 128, heads = 4, ff = 256, encoder_layers = 2, decoder_layers = 2, latent = 64, max_time = 240;
  bool learned_positions = true, encoder_attention = true;
};

// The fields of its config (model_registry.h) and the struct from a complete config.
std::vector<ConfigField> transformer_ae_fields();
TransformerAEConfig transformer_ae_config(const nlohmann::json& config);
void check_transformer_ae_config(const nlohmann::json& config, const FieldWhere& where);
ModelKind transformer_ae_kind();

class TransformerAE : public Autoencoder {
 public:
  explicit TransformerAE(TransformerAEConfig config);
  std::string kind() const override { return "tae"; }
  nlohmann::json config() const override;
  void init(uint64_t seed) override;
  std::vector<nn::Param<float>*> params() override;
  int latent_channels() const override { return c_.latent; }
  int latent_stride() const override { return 1; }
  std::unique_ptr<Workspace> make_workspace() const override;
  void encode(const MatrixF& x, int batch, MatrixF& z, Workspace& ws, std::mt19937_64* rng) const override;
  void decode(const MatrixF& z, int batch, MatrixF& y, Workspace& ws, std::mt19937_64* rng) const override;
  void decode_backward(const MatrixF& dy, int batch, MatrixF& dz, Workspace& ws) override;
  void decode_input_gradient(const MatrixF& dy, int batch, MatrixF& dz, Workspace& ws) const override;
  void encode_backward(const MatrixF& dz, int batch, Workspace& ws) override;
  // Passes over a batch run in groups of whole windows, one task each (the
  // default), or over the whole batch at once: the same bits, the reference
  // the grouped passes are tested and timed against.
  void set_grouped(bool grouped) { grouped_ = grouped; }
  // The tasks a pass over `batch` windows of `time` frames runs as (the
  // fewer of the two stacks').
  int task_groups(int batch, int time) const;

 private:
  // Whole windows per task of a pass (synth/transformer_ae.cpp): a batch is
  // cut into `count` groups of `windows` (the last also holds the rest), each run
  // through the whole stack as one task on the pool.
  struct Groups {
    int count = 1, windows = 1, time = 0;
  };
  struct Stack {  // projection in, positions, layers, final LN, projection out
    nn::Linear<float> in, out;
    nn::PositionalEncoding<float> pos;
    std::vector<nn::EncoderLayer<float>> layers;
    nn::LayerNorm<float> norm;
    struct Cache {  // one group's
      std::vector<nn::EncoderLayer<float>::Cache> layers;
      nn::LayerNorm<float>::Cache norm;
      std::vector<MatrixF> acts;   // acts[i] = input of layer i; acts[n] = output of the last
      std::vector<MatrixF> grads;  // backward: d acts[i]
      MatrixF x_in, projected, normed, y;
      MatrixF dy, dnormed, dx;
    };
    Groups plan_groups(int batch, int time, bool grouped) const;
    void forward(const MatrixF& x, const Groups& g, int batch, MatrixF& y, std::vector<Cache>& caches) const;
    void backward_input(const MatrixF& dy, const Groups& g, int batch, MatrixF* dx, std::vector<Cache>& caches) const;
    void backward(const MatrixF& dy, const Groups& g, int batch, MatrixF* dx, std::vector<Cache>& caches, std::vector<MatrixF>& stacked);
    void params(std::vector<nn::Param<float>*>& out_params);

   private:
    template <class Self>
    static void backward_rows(Self& self, int windows, MatrixF* dx, Cache& c);
    std::vector<nn::GradTerm<float>> grad_terms(Cache& c);
  };
  struct Work : Workspace {
    Groups enc_groups, dec_groups;
    std::vector<Stack::Cache> enc, dec;
    std::vector<MatrixF> stacked;  // a term's rows of all groups (nn/grad_terms.h)
  };
  TransformerAEConfig c_;
  bool grouped_ = true;
  Stack enc_, dec_;
};

}  // namespace strider
