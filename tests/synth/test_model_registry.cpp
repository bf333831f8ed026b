// The registry of model kinds (synth/model_registry.h): every kind's config
// round-trips through its weights file, bad fields are located, and the
// feed-forward-encoder kind really has no temporal context in its encoder.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "core/error.h"
#include "motion/features.h"
#include "synth/model_file.h"
#include "synth/model_registry.h"
#include "synth_fixtures.h"
#include "test_support.h"

using namespace strider;

namespace {

// A small model of each kind, so the test runs in milliseconds.
nlohmann::json small(const ModelKind& kind) {
  nlohmann::json given = nlohmann::json::object();
  for (const ConfigField& f : kind.fields) {
    if (f.key == "dim") given["dim"] = 16;
    if (f.key == "ff") given["ff"] = 32;
    if (f.key == "latent") given["latent"] = 8;
    if (f.key == "channels") given["channels"] = 12;
    if (f.key == "kernel") given["kernel"] = 5;
    if (f.key == "max_time") given["max_time"] = 32;
  }
  return complete_config(kind, given, [](const std::string& key) { return Where{"test", 0, key}; });
}

std::string config_error_of(const nlohmann::json& config) {
  try {
    make_autoencoder(config, "weights.safetensors");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ModelRegistry, NamesAreUniqueAndEveryShippedKindIsThere) {
  std::set<std::string> names;
  for (const ModelKind& k : model_kinds()) {
    EXPECT_TRUE(names.insert(k.name).second) << k.name << " registered twice";
    EXPECT_FALSE(k.label.empty()) << k.name;
    EXPECT_TRUE(k.make) << k.name;
    EXPECT_EQ(find_model_kind(k.name), &k);
  }
  for (const char* shipped : {"tae", "convae", "ffae"}) EXPECT_TRUE(names.count(shipped)) << shipped;
  EXPECT_EQ(find_model_kind("rnn"), nullptr);
}

// What a weights file stores rebuilds the same architecture: the config the
// model reports is the complete config it was made from, and a saved model
// loads with the same kind, config and output.
TEST(ModelRegistry, EveryKindsConfigRoundTripsThroughItsWeightsFile) {
  test::ScratchDir dir;
  Normalization norm{std::vector<float>(kFeatures, 0.f), std::vector<float>(kFeatures, 1.f)};
  for (const ModelKind& k : model_kinds()) {
    const nlohmann::json config = small(k);
    std::unique_ptr<Autoencoder> model = make_autoencoder(config, "test");
    EXPECT_EQ(model->kind(), k.name);
    EXPECT_EQ(model->config(), config) << k.name;
    model->init(3);
    save_model(dir / (k.name + ".safetensors"), *model, norm, {});
    ModelFile loaded = load_model(dir / (k.name + ".safetensors"));
    EXPECT_EQ(loaded.model->kind(), k.name);
    EXPECT_EQ(loaded.model->config(), config);
    MatrixF x = test::noise_features(32, 5), a, b;
    model->reconstruct(x, 1, a);
    loaded.model->reconstruct(x, 1, b);
    EXPECT_EQ((a - b).cwiseAbs().maxCoeff(), 0.f) << k.name;
  }
}

TEST(ModelRegistry, BadConfigsNameTheFileAndTheField) {
  EXPECT_NE(config_error_of({{"kind", "rnn"}}).find("config.kind"), std::string::npos);
  EXPECT_NE(config_error_of({{"kind", "rnn"}}).find("\"ffae\""), std::string::npos) << "the message lists the kinds there are";
  EXPECT_NE(config_error_of({{"kind", "tae"}, {"dim", 0}}).find("weights.safetensors: config.dim: expected a positive integer"), std::string::npos)
      << config_error_of({{"kind", "tae"}, {"dim", 0}});
  EXPECT_NE(config_error_of({{"kind", "tae"}, {"dim", "wide"}}).find("config.dim"), std::string::npos);
  EXPECT_NE(config_error_of({{"kind", "tae"}, {"dim", 12288}, {"heads", 4}}).find("config.dim: expected a positive integer of at most 4096"),
            std::string::npos)
      << "a 1 KB file may not ask for 7 GB of weights";
  EXPECT_NE(config_error_of({{"kind", "tae"}, {"dim", 30}, {"heads", 4}}).find("config.heads"), std::string::npos);
  EXPECT_NE(config_error_of({{"kind", "tae"}, {"positions", "rotary"}}).find("config.positions"), std::string::npos);
  EXPECT_NE(config_error_of({{"kind", "tae"}, {"encoder_attention", "yes"}}).find("config.encoder_attention"), std::string::npos);
  EXPECT_NE(config_error_of({{"kind", "convae"}, {"dropout", 1.5}}).find("config.dropout"), std::string::npos);
  EXPECT_NE(config_error_of({{"kind", "convae"}, {"alpha", -1}}).find("config.alpha"), std::string::npos);
  EXPECT_NE(config_error_of({{"kind", "ffae"}, {"encoder_attention", true}}).find("config.encoder_attention: not a field of ffae"),
            std::string::npos)
      << "ffae never has encoder attention, so a file claiming it is not one";
  EXPECT_NE(config_error_of({{"kind", "convae"}, {"dim", 128}}).find("config.dim"), std::string::npos);
  EXPECT_EQ(config_error_of({{"kind", "convae"}}), "") << "missing fields take their defaults (files older than a field)";
}

TEST(ModelRegistry, FieldValuesFromTheCommandLineAreTyped) {
  const ModelKind& tae = *find_model_kind("tae");
  const ConfigField* dim = nullptr;
  for (const ConfigField& f : tae.fields) dim = f.key == "dim" ? &f : dim;
  ASSERT_NE(dim, nullptr);
  EXPECT_EQ(field_value_from_text(*dim, "96", Where{"", 0, "--dim"}), 96);
  EXPECT_THROW(field_value_from_text(*dim, "96x", Where{"", 0, "--dim"}), InputError);
  EXPECT_THROW(field_value_from_text(*dim, "", Where{"", 0, "--dim"}), InputError);
  const ConfigField* dropout = nullptr;
  for (const ConfigField& f : find_model_kind("convae")->fields) dropout = f.key == "dropout" ? &f : dropout;
  ASSERT_NE(dropout, nullptr);
  EXPECT_EQ(field_value_from_text(*dropout, "0.25", Where{}), 0.25);
}

// The ffae kind's encoder sees one frame at a time: changing frame 5 changes
// only latent 5. The TransformerAE's attention spreads it to every frame.
TEST(ModelRegistry, TheFeedForwardEncoderKindHasNoTemporalContext) {
  for (const char* name : {"ffae", "tae"}) {
    std::unique_ptr<Autoencoder> model = make_autoencoder(small(*find_model_kind(name)), "test");
    model->init(11);
    auto ws = model->make_workspace();
    MatrixF x = test::noise_features(32, 7), z0, z1;
    model->encode(x, 1, z0, *ws, nullptr);
    x.row(5) = test::noise_features(1, 8);
    model->encode(x, 1, z1, *ws, nullptr);
    const float at_5 = (z1.row(5) - z0.row(5)).cwiseAbs().maxCoeff();
    const float elsewhere =
        std::max((z1.topRows(5) - z0.topRows(5)).cwiseAbs().maxCoeff(), (z1.bottomRows(26) - z0.bottomRows(26)).cwiseAbs().maxCoeff());
    EXPECT_GT(at_5, 1e-3f) << name;
    if (std::string(name) == "ffae")
      EXPECT_EQ(elsewhere, 0.f) << "a per-frame encoder";
    else
      EXPECT_GT(elsewhere, 1e-4f) << "attention mixes frames";
  }
}
