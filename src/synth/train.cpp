#include "synth/train.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "core/error.h"
#include "core/text.h"
#include "core/files.h"
#include "core/log.h"
#include "motion/features.h"
#include "nn/adam.h"
#include "nn/loss.h"
#include "synth/model_file.h"
#include "synth/model_registry.h"
#include "synth/training_loop.h"

namespace strider {

namespace {

std::string rng_state(const std::mt19937_64& rng) {
  std::ostringstream s;
  s << rng;
  return s.str();
}

void write_log(const std::filesystem::path& path, const nlohmann::json& rows) {
  std::string csv = "epoch,train_loss,validation_loss,lr,seconds,windows_per_second\n";
  char buf[256];
  for (auto& r : rows) {
    std::snprintf(buf, sizeof buf, "%d,%.6g,%.6g,%.3g,%.1f,%.1f\n", r["epoch"].get<int>(), r["train"].get<double>(),
                  r["validation"].get<double>(), r["lr"].get<double>(), r["seconds"].get<double>(), r["wps"].get<double>());
    csv += buf;
  }
  write_file_atomic(path, csv);
}

}  // namespace

double reconstruction_loss(const Autoencoder& model, const WindowSet& windows, int batch) {
  if (windows.count() == 0) return 0;
  std::vector<int> order(size_t(windows.count()));
  std::iota(order.begin(), order.end(), 0);
  MatrixF x, y;
  double sum = 0;
  for (size_t first = 0; first < order.size(); first += size_t(batch)) {
    int n = int(std::min<size_t>(size_t(batch), order.size() - first));
    gather_windows(windows.data, windows.length, order, first, n, x);
    model.reconstruct(x, n, y);
    sum += double((y - x).squaredNorm());
  }
  return sum / double(windows.data.size());
}

TrainResult train_autoencoder(const TrainOptions& o, const WindowSet& train, const WindowSet& validation, const Normalization& norm) {
  if (train.count() == 0) fail(Where{"", 0, "train.data"}, "no training windows (check the split and the folder)");
  const std::string ctx = o.out.string();
  std::unique_ptr<Autoencoder> model = make_autoencoder(o.model, "model config");
  std::unique_ptr<Autoencoder::Workspace> work = model->make_workspace();
  model->init(o.seed);
  std::vector<nn::Param<float>*> params = model->params();
  nn::Adam<float> adam({o.lr, 0.9, 0.999, 1e-8, o.weight_decay, o.clip_norm});
  // models/tae.safetensors → models/tae.ckpt.safetensors, as the docs say.
  std::filesystem::path ckpt = o.checkpoint.empty() ? std::filesystem::path(o.out).replace_extension(".ckpt.safetensors") : o.checkpoint;
  std::filesystem::path csv = o.out;
  csv.replace_extension(".csv");

  std::mt19937_64 rng(o.seed * 0x9E3779B97F4A7C15ull + 1);
  LoopState resumed;
  nlohmann::json log_rows = nlohmann::json::array();
  if (o.resume) {
    std::error_code ec;
    if (!std::filesystem::exists(ckpt, ec)) fail(Where{ckpt.string(), 0, "train.resume"}, "no checkpoint to resume from");
    Normalization saved;
    nlohmann::json st = load_checkpoint(ckpt, *model, saved);
    try {
      resumed.epoch = st.at("epoch").get<int>();
      resumed.best = st.at("best").get<double>();
      resumed.best_epoch = st.at("best_epoch").get<int>();
      resumed.stale = st.at("stale").get<int>();
      adam.set_steps(st.at("steps").get<long>());
      std::istringstream(st.at("rng").get<std::string>()) >> rng;
      log_rows = st.at("log");
      if (!log_rows.is_array() || resumed.epoch < 0 || resumed.stale < 0) throw std::invalid_argument("out of range");
    } catch (const std::exception& e) {  // a checkpoint edited or damaged by hand
      fail(Where{ckpt.string(), 0, "__metadata__.state"}, "expected the training state strider writes: " + json_message(e));
    }
    log_info("resuming " + ckpt.string() + " after epoch " + std::to_string(resumed.epoch));
  }

  // Mirrored copies are made once; each window picks one of the two per epoch.
  MatrixF mirrored;
  if (o.mirror) {
    mirrored = train.data;
    norm.invert(mirrored);
    mirror_features(mirrored);
    norm.apply(mirrored);
  }

  const int n = train.count();
  TrainResult result;
  result.parameters = model->parameter_count();
  log_info("training " + model->kind() + " (" + std::to_string(result.parameters) + " parameters) on " + std::to_string(n) + " windows" +
           (o.mirror ? " + mirrors" : "") + ", validating on " + std::to_string(validation.count()) + "; epochs " +
           std::to_string(resumed.epoch + 1) + ".." + std::to_string(o.epochs));
  MatrixF x, z, y, dy, dz;
  std::vector<uint8_t> flip(static_cast<size_t>(n));
  TrainingLoop loop;
  loop.epochs = o.epochs;
  loop.patience = o.patience;
  loop.batch = o.batch;
  loop.windows = n;
  loop.begin_epoch = [&] {
    for (auto& f : flip) f = o.mirror ? uint8_t(rng() & 1u) : 0;
  };
  loop.step = [&](const std::vector<int>& order, size_t first, int count) {
    x.resize(Eigen::Index(count) * train.length, kFeatures);
    for (int i = 0; i < count; ++i) {
      int w = order[first + size_t(i)];
      const MatrixF& src = flip[size_t(w)] ? mirrored : train.data;
      x.middleRows(Eigen::Index(i) * train.length, train.length) = src.middleRows(Eigen::Index(w) * train.length, train.length);
    }
    model->zero_grad();
    model->encode(x, count, z, *work, &rng);
    model->decode(z, count, y, *work, &rng);
    float loss = nn::mse_loss(y, x, dy);
    model->decode_backward(dy, count, dz, *work);
    model->encode_backward(dz, count, *work);
    loss += model->regularize();
    if (!std::isfinite(loss)) fail(Where{ctx, 0, "train.lr"}, "training diverged (loss is not finite); lower the learning rate");
    adam.step(params);
    return double(loss);
  };
  loop.validate = [&](double train_loss) { return validation.count() ? reconstruction_loss(*model, validation) : train_loss; };
  loop.save_best = [&](const EpochRecord& r) {
    nlohmann::json info = o.info;
    info["epoch"] = r.epoch;
    info["validation_loss"] = r.validation;
    save_model(o.out, *model, norm, info);
  };
  loop.end_epoch = [&](const EpochRecord& r) {
    log_rows.push_back({{"epoch", r.epoch},
                        {"train", r.train_loss},
                        {"validation", r.validation},
                        {"lr", o.lr},
                        {"seconds", r.seconds},
                        {"wps", r.windows_per_second}});
    write_log(csv, log_rows);
    const LoopState& s = *r.state;
    nlohmann::json state = {{"epoch", s.epoch}, {"best", s.best},        {"best_epoch", s.best_epoch},
                            {"stale", s.stale}, {"steps", adam.steps()}, {"rng", rng_state(rng)},
                            {"log", log_rows}};
    save_checkpoint(ckpt, *model, norm, state);
  };
  static_cast<TrainingOutcome&>(result) = outcome_of(run_training_loop(loop, rng, resumed));
  return result;
}

}  // namespace strider
