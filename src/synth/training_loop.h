// The one epoch loop every trainer runs (autoencoders, ControlMappers,
// FootstepNet): shuffle, batches, timing, best weights by validation loss,
// early stopping, the progress line. What differs between networks comes in
// as hooks: one batch's step, the validation loss, saving the best weights,
// and the per-epoch log and checkpoint.
//
// The loop draws from `rng` exactly once per epoch (the shuffle) before
// `begin_epoch`, so a trainer that draws more (mirror flips, dropout) keeps
// one deterministic stream, and a resumed run continues it.
#pragma once
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace strider {

// The loop's own state: what a checkpoint stores to resume.
struct LoopState {
  int epoch = 0;  // epochs done
  int best_epoch = 0, stale = 0;
  double best = std::numeric_limits<double>::infinity();
};

// One finished epoch, as the hooks see it.
struct EpochRecord {
  int epoch = 0;             // 1-based
  double train_loss = 0;     // mean over its batches
  double validation = 0;     // from `validate`
  double seconds = 0;        // since the loop started
  double epoch_seconds = 0;  // this epoch's batches
  double windows_per_second = 0;
  bool improved = false;
  const LoopState* state = nullptr;  // after this epoch
};

struct TrainingLoop {
  std::string label = "epoch";  // the progress line's unit: "epoch", "mapper epoch", ...
  int epochs = 1, patience = 25, batch = 32;
  int windows = 0;  // training examples; each epoch visits all of them in a shuffled order

  std::function<void()> begin_epoch;  // after the shuffle
  // One batch: the windows order[first .. first + count); returns its loss
  // after the parameter update.
  std::function<double(const std::vector<int>& order, size_t first, int count)> step;
  // The validation loss, given the epoch's mean training loss (returned when there is no validation set).
  std::function<double(double train_loss)> validate;
  std::function<void(const EpochRecord&)> save_best;  // the epoch improved on the best
  std::function<void(const EpochRecord&)> end_epoch;  // logs and checkpoint, every epoch
  // The progress line's status; empty: "train L  val V  best B @E  N win/s".
  std::function<std::string(const EpochRecord&)> status;
};

struct LoopResult {
  LoopState state;
  int epochs_run = 0;                          // including a resumed run's earlier ones
  double seconds = 0, windows_per_second = 0;  // this run; windows/s over the batches alone
};

// What every trainer reports (each trainer's result adds its own).
struct TrainingOutcome {
  int epochs_run = 0, best_epoch = 0;
  double best_validation = 0, seconds = 0, windows_per_second = 0;
};
TrainingOutcome outcome_of(const LoopResult& result);

// Runs epochs state.epoch + 1 .. loop.epochs, stopping early after
// loop.patience epochs without a better validation loss.
LoopResult run_training_loop(const TrainingLoop& loop, std::mt19937_64& rng, LoopState state = {});

}  // namespace strider
