// The one place that knows each kind of motion autoencoder strider trains and
// runs. A kind is a descriptor: its name (the weights' `config.kind`, `strider
// train MODEL`, a shot subject's `kind`, and the stem of
// models/NAME_mapper.safetensors), its label and colour, its config fields
// (types, defaults, ranges, help) and its factory. Weights files, `strider
// train`'s options and --help, shot files, synthesizers, the sidecar's input
// hashes, eval and the benchmarks all read from here, so a new kind is its own
// files plus one line in model_registry.cpp (docs/models.md "Adding a kind").
#pragma once
#include <array>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/error.h"
#include "synth/autoencoder.h"

namespace strider {

// Where a config field is named in errors: "config.dim" in a weights file,
// "--dim" on the command line.
using FieldWhere = std::function<Where(const std::string& key)>;

struct ConfigField {
  enum class Type {
    Count,   // an integer ≥ 1
    Number,  // a finite number in [min, max)
    Choice,  // one of `choices`
    Flag,    // true or false
  };
  std::string key;  // JSON key; the CLI option is --key with '_' as '-' ("--no-key" for a flag that defaults to true)
  Type type = Type::Count;
  nlohmann::json fallback;  // the default, also for files written before the field existed
  std::string help;
  double min = 0, max = 0;           // Number: [min, max); Count: at most max (when > 0)
  std::vector<std::string> choices;  // Choice
};

struct ModelKind {
  std::string name;                               // "tae"
  std::string label;                              // "TransformerAE"
  std::string summary;                            // one line for --help and docs
  std::array<float, 3> colour{0.7f, 0.5f, 0.4f};  // a shot panel's default linear albedo
  bool baseline = false;                          // listed first in the reconstruction table, as in the thesis's Table 4.2
  bool in_default_shot = false;                   // a shot without [[subject]] tables shows it
  bool nonnegative_latent = false;                // its code is a ReLU's output, so the ControlMapper ends in one
  double learning_rate = 5e-4;                    // `strider train`'s default
  // The constrained refinement's latent prior (synthesize.h ConstrainOptions),
  // chosen per kind on validation: the prior sums |z − z_mapper|² over a
  // step's channels, and the kinds' latents differ in width and rate
  // (docs/synthesis.md, "The latent prior").
  double refinement_prior = 10;
  std::vector<ConfigField> fields;
  // Checks between fields, after each passed its own (dim a multiple of heads).
  std::function<void(const nlohmann::json& config, const FieldWhere& where)> check;
  // An untrained model from a complete, valid config.
  std::function<std::unique_ptr<Autoencoder>(const nlohmann::json& config)> make;
};

// In the order shots and tables list them.
const std::vector<ModelKind>& model_kinds();
const ModelKind* find_model_kind(const std::string& name);
std::vector<std::string> model_kind_names();

// `given` holds some of the kind's fields; returns the complete config
// ({"kind": name} and every field, defaults filled in), failing at where(key)
// on an unknown key, a wrong type or a value out of range.
nlohmann::json complete_config(const ModelKind& kind, const nlohmann::json& given, const FieldWhere& where);

// A field's value from command-line text, typed as the field says; fails at `where`.
nlohmann::json field_value_from_text(const ConfigField& field, const std::string& text, const Where& where);

// Builds an untrained model from its config ({"kind": NAME, ...}); errors name
// `context` (a file) and the bad field as "config.KEY".
std::unique_ptr<Autoencoder> make_autoencoder(const nlohmann::json& config, const std::string& context);

}  // namespace strider
