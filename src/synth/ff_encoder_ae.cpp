#include "synth/ff_encoder_ae.h"

namespace strider {

namespace {
TransformerAEConfig without_encoder_attention(TransformerAEConfig c) {
  c.encoder_attention = false;
  return c;
}
}  // namespace

ModelKind feed_forward_encoder_ae_kind() {
  ModelKind k = transformer_ae_kind();
  k.name = "ffae";
  k.label = "FF-encoder TAE";
  k.summary = "ablation (thesis §4.3.3): the TransformerAE with a per-frame feed-forward encoder";
  k.colour = {0.78f, 0.66f, 0.20f};
  k.in_default_shot = false;
  std::erase_if(k.fields, [](const ConfigField& f) { return f.key == "encoder_attention"; });
  k.make = [](const nlohmann::json& c) -> std::unique_ptr<Autoencoder> {
    return std::make_unique<FeedForwardEncoderAE>(transformer_ae_config(c));
  };
  return k;
}

FeedForwardEncoderAE::FeedForwardEncoderAE(TransformerAEConfig config) : TransformerAE(without_encoder_attention(config)) {}

nlohmann::json FeedForwardEncoderAE::config() const {
  nlohmann::json c = TransformerAE::config();
  c.erase("encoder_attention");
  return c;
}

}  // namespace strider
