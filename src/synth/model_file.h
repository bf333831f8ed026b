// Self-describing weights files: safetensors with every parameter under its
// layer name, the normalization as `norm.mean` / `norm.std` (73), and in the
// metadata the architecture (`config`, JSON) and how it was trained (`info`,
// JSON). Checkpoints add the Adam moments and the training state so
// `strider train --resume` continues exactly.
#pragma once
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "nn/adam.h"
#include "synth/autoencoder.h"
#include "synth/dataset.h"

namespace strider {

// The `format` metadata of these files.
inline constexpr const char* kModelFileFormat = "strider-model-1";

struct ModelFile {
  std::unique_ptr<Autoencoder> model;
  Normalization norm;
  nlohmann::json info;  // training data, command, timings, results
};

void save_model(const std::filesystem::path& path, Autoencoder& model, const Normalization& norm,
                const nlohmann::json& info);
ModelFile load_model(const std::filesystem::path& path);
// Whether a .safetensors file holds autoencoder weights (format strider-model-1),
// as opposed to a FootstepNet, a ControlMapper or a checkpoint.
bool is_autoencoder_file(const std::filesystem::path& path);

// Training state beside the weights: Adam's moments (`adam.m.NAME`,
// `adam.v.NAME`) and `state` metadata (epoch, step, rng, best loss...).
void save_checkpoint(const std::filesystem::path& path, Autoencoder& model, const Normalization& norm,
                     const nlohmann::json& state);
// Loads weights and moments into `model` (whose config must match) and returns the state.
nlohmann::json load_checkpoint(const std::filesystem::path& path, Autoencoder& model, Normalization& norm);

}  // namespace strider
