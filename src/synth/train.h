// The autoencoder training loop: shuffled mini-batches of normalized windows,
// optional mirror augmentation, Adam, a validation pass per epoch, early
// stopping, a CSV log, a checkpoint per epoch and exact resume.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "synth/dataset.h"
#include "synth/training_loop.h"

namespace strider {

struct TrainOptions {
  nlohmann::json model;              // architecture config ({"kind": ...})
  std::filesystem::path out;         // weights; the CSV log goes beside it (.csv)
  std::filesystem::path checkpoint;  // default: <out> with the extension .ckpt.safetensors
  int epochs = 300, batch = 32, patience = 25;
  double lr = 1e-3, weight_decay = 0, clip_norm = 1.0;
  uint64_t seed = 1;
  bool mirror = true, resume = false;
  nlohmann::json info;  // copied into the weights file (data, split, command)
};

struct TrainResult : TrainingOutcome {
  int64_t parameters = 0;
};

// `train` and `validation` are windows of the normalized features (their
// normalization is `norm`, stored with the weights).
TrainResult train_autoencoder(const TrainOptions& options, const WindowSet& train, const WindowSet& validation, const Normalization& norm);

// Mean squared reconstruction error (normalized units) of a model over windows, in batches.
class Autoencoder;
double reconstruction_loss(const Autoencoder& model, const WindowSet& windows, int batch = 32);

}  // namespace strider
