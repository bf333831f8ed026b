#include "synth/training_loop.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numeric>

#include "core/log.h"

namespace strider {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
}  // namespace

TrainingOutcome outcome_of(const LoopResult& r) {
  TrainingOutcome o;
  o.epochs_run = r.epochs_run;
  o.best_epoch = r.state.best_epoch;
  o.best_validation = r.state.best;
  o.seconds = r.seconds;
  o.windows_per_second = r.windows_per_second;
  return o;
}

LoopResult run_training_loop(const TrainingLoop& loop, std::mt19937_64& rng, LoopState state) {
  LoopResult result;
  result.epochs_run = state.epoch;
  const auto start = Clock::now();
  double batch_seconds = 0;
  int64_t trained = 0;
  Progress progress(loop.label, loop.epochs - state.epoch, "epochs");
  std::vector<int> order(size_t(loop.windows));
  for (int epoch = state.epoch; epoch < loop.epochs; ++epoch) {
    const auto epoch_start = Clock::now();
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    if (loop.begin_epoch) loop.begin_epoch();
    double sum = 0;
    int steps = 0;
    for (size_t first = 0; first < order.size(); first += size_t(loop.batch), ++steps) {
      const int count = int(std::min<size_t>(size_t(loop.batch), order.size() - first));
      sum += loop.step(order, first, count);
      trained += count;
    }
    EpochRecord r;
    r.epoch = epoch + 1;
    r.epoch_seconds = seconds_since(epoch_start);
    batch_seconds += r.epoch_seconds;
    r.train_loss = steps ? sum / steps : 0;
    r.windows_per_second = r.epoch_seconds > 0 ? loop.windows / r.epoch_seconds : 0;
    r.validation = loop.validate(r.train_loss);
    r.improved = r.validation < state.best;
    state.epoch = epoch + 1;
    if (r.improved) {
      state.best = r.validation;
      state.best_epoch = epoch + 1;
      state.stale = 0;
    } else {
      ++state.stale;
    }
    r.state = &state;
    r.seconds = seconds_since(start);
    if (r.improved && loop.save_best) loop.save_best(r);
    if (loop.end_epoch) loop.end_epoch(r);
    std::string status = loop.status ? loop.status(r) : "";
    if (status.empty()) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "train %.4f  val %.4f  best %.4f @%d  %.0f win/s", r.train_loss, r.validation, state.best,
                    state.best_epoch, r.windows_per_second);
      status = buf;
    }
    progress.set_status(status);
    progress.advance();
    result.epochs_run = epoch + 1;
    if (state.stale >= loop.patience) {
      progress.finish();
      log_info("early stop: validation loss has not improved for " + std::to_string(loop.patience) + " epochs");
      break;
    }
  }
  progress.finish();
  result.state = state;
  result.seconds = seconds_since(start);
  result.windows_per_second = batch_seconds > 0 ? double(trained) / batch_seconds : 0;
  return result;
}

}  // namespace strider
