// The thesis's feed-forward-encoder ablation (§4.3.3) as a model kind of its
// own, "ffae": the TransformerAE with every encoder layer a per-frame
// feed-forward block (no self-attention), so each frame's latent sees only
// that frame; the decoder keeps its attention and with it the window's
// context. docs/models.md measured it level with the TransformerAE on
// reconstruction, which makes it the small, cheap-to-encode variant.
#pragma once
#include "synth/transformer_ae.h"

namespace strider {

ModelKind feed_forward_encoder_ae_kind();  // its registry descriptor (model_registry.h)

class FeedForwardEncoderAE : public TransformerAE {
 public:
  // `config.encoder_attention` is ignored: this kind never has it.
  explicit FeedForwardEncoderAE(TransformerAEConfig config);
  std::string kind() const override { return "ffae"; }
  nlohmann::json config() const override;  // the TransformerAE's, without "encoder_attention"
};

}  // namespace strider
