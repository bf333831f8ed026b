// Training a ControlMapper against a frozen, pretrained decoder (thesis
// §3.3.3, eq. 3.6–3.8): loss = ‖decode(mapper(C, F)) − X‖² over normalized
// 240-frame windows, where C is the window's control, F the square-wave
// contacts regenerated from its own footstep parameters (what synthesis
// feeds), and X the window itself. Only the mapper's weights move; the
// autoencoder's stay as shipped. Mirror augmentation as for the autoencoders.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "synth/dataset.h"

namespace strider {

struct MapperTraining {
  std::filesystem::path autoencoder;  // pretrained weights (frozen)
  std::filesystem::path out;          // mapper weights; the CSV log goes beside it
  int context = 12, epochs = 100, batch = 32, patience = 20;
  double latent_sigma = 4;  // frames: the mapper's fixed low-pass (control_mapper.h)
  double lr = 1e-4, weight_decay = 1e-4, clip_norm = 1.0;
  uint64_t seed = 1;
  bool mirror = true;
  nlohmann::json info;  // copied into the weights file
};

struct MapperTrainResult {
  int epochs_run = 0, best_epoch = 0;
  double best_validation = 0, seconds = 0, windows_per_second = 0;
};

// Trains on the clips whose subject has role "train", keeps the weights of
// the epoch with the lowest loss on "validation".
MapperTrainResult train_control_mapper(const std::vector<DatasetClip>& clips, const Split& split, const MapperTraining& t);

}  // namespace strider
