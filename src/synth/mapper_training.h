// Training a ControlMapper against a frozen, pretrained decoder (thesis
// §3.3.3, eq. 3.6–3.8): loss = ‖decode(mapper(C, F)) − X‖² over normalized
// 240-frame windows, where C is the window's control, F the square-wave
// contacts regenerated from its own footstep parameters (what synthesis
// feeds), and X the window itself. Only the mapper's weights move; the
// autoencoder's stay as shipped. Mirror augmentation as for the autoencoders.
// With constraint_loss λ > 0 (issue 12, item 4) the loss gains the costs the
// latent refinement minimizes (synth/constraints.h), per decoded window:
//   loss = ‖y − X‖²/N + λ · mean_b cost(denormalize(y_b); targets_b)
// where targets_b are the window's own control, its square-wave contacts and
// the median bone lengths of the captured window. Epochs are chosen by the
// same sum on the validation windows. The validation costs are measured and
// logged (CSV column validation_constraint) whatever λ is.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "synth/constraints.h"
#include "synth/dataset.h"
#include "synth/training_loop.h"

namespace strider {

struct MapperTraining {
  std::filesystem::path autoencoder;  // pretrained weights (frozen)
  std::filesystem::path out;          // mapper weights; the CSV log goes beside it
  int context = 12, epochs = 100, batch = 32, patience = 20;
  double latent_sigma = 4;  // frames: the mapper's fixed low-pass (control_mapper.h)
  double lr = 1e-4, weight_decay = 1e-4, clip_norm = 1.0;
  double constraint_loss = 0;  // λ; 0: the thesis's reconstruction loss alone
  ConstraintWeights constraint_weights;
  uint64_t seed = 1;
  bool mirror = true;
  bool mask_padding = false;  // --mask-padding: no loss on the rows that pad a short clip's window
  int run_repeats = 1;        // --run-repeats: each training run (median forward speed > 2 m/s) this many times
  nlohmann::json info;        // copied into the weights file
};

struct MapperTrainResult : TrainingOutcome {
  double best_validation_mse = 0, best_validation_constraint = 0;  // the two parts of best_validation
};

// Trains on the clips whose subject has role "train", keeps the weights of
// the epoch with the lowest loss on "validation".
MapperTrainResult train_control_mapper(const std::vector<DatasetClip>& clips, const Split& split, const MapperTraining& t);

}  // namespace strider
