#include "synth/mapper_training.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>

#include "core/error.h"
#include "core/files.h"
#include "core/log.h"
#include "core/text.h"
#include "nn/adam.h"
#include "nn/loss.h"
#include "synth/control_mapper_file.h"
#include "synth/footsteps.h"
#include "synth/model_file.h"
#include "synth/time_reversal.h"
#include "synth/training_loop.h"
#include "synth/training_run.h"

namespace strider {

namespace {

using Clock = std::chrono::steady_clock;

// Inputs (the mapper's 7 channels, with regenerated contacts) and targets
// (all 73) of the clips with `role`, normalized, plus their mirrors.
struct MapperData {
  MatrixF inputs, targets;
  int windows = 0, length = 240;
  std::vector<int> valid;                      // per window: frames of real motion; the padding after them carries no loss
  std::vector<ConstraintTargets> constraints;  // per window, when the loss has them
};

// Which rows of a batch of windows order[first..first + n) carry loss: all,
// or with `mask_padding` only the real motion. A run of 68 frames fills a
// 240-frame window with 172 copies of its last pose under a running request;
// counted, they might teach the mapper that a run stands still. Masked, the
// validation walks measured worse and the runs hovered as much
// (docs/synthesis.md, Decisions), so the shipped mappers count every row.
std::vector<uint8_t> loss_rows(const MapperData& d, const std::vector<int>& order, size_t first, int n, bool mask_padding) {
  std::vector<uint8_t> mask(size_t(n) * size_t(d.length), mask_padding ? 0 : 1);
  for (int b = 0; mask_padding && b < n; ++b)
    for (int t = 0; t < d.valid[size_t(order[first + size_t(b)])]; ++t) mask[size_t(b) * size_t(d.length) + size_t(t)] = 1;
  return mask;
}

// The refinement's targets for one raw window: its control, the contacts it
// is fed (square waves) and the captured window's bone lengths.
ConstraintTargets window_constraints(const MatrixF& truth, const MatrixF& fed, const Normalization& norm) {
  Contacts contacts(size_t(truth.rows()));
  for (Eigen::Index t = 0; t < truth.rows(); ++t)
    for (int j = 0; j < 4; ++j) contacts[size_t(t)][size_t(j)] = fed(t, kFeatContacts + j) > 0.5f;
  ConstraintTargets c =
      constraint_targets(truth.middleCols(kFeatVelX, 3), contacts, {norm.std[kFeatVelX], norm.std[kFeatVelZ], norm.std[kFeatYaw]});
  c.bone_cm = median_bone_lengths(truth);
  return c;
}

MapperData mapper_data(const std::vector<DatasetClip>& clips, const std::vector<DatasetClip>& regenerated, const std::vector<int>& ids,
                       const Normalization& norm, bool mirror, bool constraints) {
  WindowSet truth = make_windows(clips, ids), fed = make_windows(regenerated, ids);
  MapperData d;
  d.windows = truth.count() * (mirror ? 2 : 1);
  d.valid = truth.valid;
  if (mirror) d.valid.insert(d.valid.end(), truth.valid.begin(), truth.valid.end());
  d.targets.resize(Eigen::Index(d.windows) * truth.length, kFeatures);
  MatrixF in(d.targets.rows(), kFeatures);
  d.targets.topRows(truth.data.rows()) = truth.data;
  in.topRows(truth.data.rows()) = fed.data;
  if (mirror) {
    mirror_features(truth.data);
    mirror_features(fed.data);
    d.targets.bottomRows(truth.data.rows()) = truth.data;
    in.bottomRows(truth.data.rows()) = fed.data;
  }
  if (constraints)
    for (int w = 0; w < d.windows; ++w) {
      const Eigen::Index at = Eigen::Index(w) * truth.length;
      d.constraints.push_back(window_constraints(d.targets.middleRows(at, truth.length), in.middleRows(at, truth.length), norm));
    }
  norm.apply(d.targets);
  norm.apply(in);
  d.inputs = mapper_inputs(in);
  return d;
}

// Σ_b cost_b over the n decoded windows y (normalized) of order[first..];
// with dy, adds `scale` · d cost_b / d y_b to it.
double constraint_loss(const MatrixF& y, const std::vector<int>& order, size_t first, int n, const MapperData& d, const Normalization& norm,
                       const ConstraintWeights& w, double scale, MatrixF* dy) {
  double sum = 0;
  MatrixF raw, g;
  for (int b = 0; b < n; ++b) {
    const Eigen::Index at = Eigen::Index(b) * d.length;
    raw = y.middleRows(at, d.length);
    norm.invert(raw);
    sum += constraint_cost(raw, d.constraints[size_t(order[first + size_t(b)])], w, dy ? &g : nullptr).total(w);
    if (!dy) continue;
    for (Eigen::Index k = 0; k < g.cols(); ++k)
      dy->block(at, k, d.length, 1) += float(scale * norm.std[size_t(k)]) * g.col(k);  // raw = y·std + mean
  }
  return sum;
}

struct LossParts {
  double mse = 0, constraint = 0;
  double total(double lambda) const { return mse + lambda * constraint; }
};

LossParts validation_loss(const ControlMapper& mapper, const Autoencoder& ae, const MapperData& d, const Normalization& norm,
                          const MapperTraining& t) {
  LossParts l;
  if (d.windows == 0) return l;
  std::vector<int> order(size_t(d.windows));
  std::iota(order.begin(), order.end(), 0);
  MatrixF x, target, z, y;
  ControlMapper::Work mapper_work;
  std::unique_ptr<Autoencoder::Workspace> decoder_work = ae.make_workspace();
  double rows = 0;
  for (size_t first = 0; first < order.size(); first += size_t(t.batch)) {
    int n = int(std::min<size_t>(size_t(t.batch), order.size() - first));
    gather_windows(d.inputs, d.length, order, first, n, x);
    gather_windows(d.targets, d.length, order, first, n, target);
    mapper.forward(x, n, z, mapper_work);
    ae.decode(z, n, y, *decoder_work, nullptr);
    // The sum of squared errors over the counted rows (all of them without
    // --mask-padding, as the shipped mappers were chosen).
    const std::vector<uint8_t> mask = loss_rows(d, order, first, n, t.mask_padding);
    MatrixF diff = y - target;
    for (Eigen::Index r = 0; r < diff.rows(); ++r)
      if (!mask[size_t(r)]) diff.row(r).setZero();
    l.mse += double(diff.squaredNorm());
    rows += double(std::count(mask.begin(), mask.end(), uint8_t(1)));
    if (!d.constraints.empty()) l.constraint += constraint_loss(y, order, first, n, d, norm, t.constraint_weights, 0, nullptr);
  }
  l.mse /= std::max(rows, 1.0) * double(d.targets.cols());
  l.constraint /= double(d.windows);
  return l;
}

}  // namespace

MapperTrainResult train_control_mapper(const std::vector<DatasetClip>& clips, const Split& split, const MapperTraining& t) {
  ModelFile ae = load_model(t.autoencoder);
  std::vector<DatasetClip> regenerated = clips;
  for (auto& c : regenerated) set_feature_contacts(c.features, regenerated_contacts(c.features));
  const bool constrained = t.constraint_loss > 0;
  std::vector<int> train_ids = clips_with_role(clips, split, "train");
  if (t.run_repeats > 1) {
    // Runs are 22 short clips, 2 % of the windows: seen more often, does the mapper learn them?
    const size_t n = train_ids.size();
    for (size_t i = 0; i < n; ++i)
      if (median_forward_speed(clips[size_t(train_ids[i])].features) > 2.0)
        for (int k = 1; k < t.run_repeats; ++k) train_ids.push_back(train_ids[i]);
    log_info("repeating the " + std::to_string((train_ids.size() - n) / size_t(t.run_repeats - 1)) + " training runs " +
             std::to_string(t.run_repeats) + " times (--run-repeats)");
  }
  MapperData train = mapper_data(clips, regenerated, train_ids, ae.norm, t.mirror, constrained);
  MapperData val = mapper_data(clips, regenerated, clips_with_role(clips, split, "validation"), ae.norm, false, true);
  if (train.windows == 0) fail(Where{"", 0, "train.data"}, "no training windows for the control mapper");

  ControlMapperConfig mc = mapper_config_for(*ae.model, t.context);
  mc.latent_sigma = t.latent_sigma;
  ControlMapper mapper(mc);
  mapper.init(t.seed);
  std::vector<nn::Param<float>*> params = mapper.params();
  nn::Adam<float> adam({t.lr, 0.9, 0.999, 1e-8, t.weight_decay, t.clip_norm});
  std::mt19937_64 rng(t.seed * 0x9E3779B97F4A7C15ull + 3);
  std::filesystem::path csv_path = t.out;
  csv_path.replace_extension(".csv");
  std::string csv = "epoch,train_loss,validation_loss,seconds,windows_per_second,train_constraint,validation_constraint\n";

  log_info("training a control mapper for " + ae.model->kind() + " (" + t.autoencoder.string() + ", frozen) on " +
           std::to_string(train.windows) + " windows" + (t.mirror ? " (with mirrors)" : "") + ", validating on " +
           std::to_string(val.windows) +
           (constrained ? ", with the refinement's costs as a loss (weight " + format_number(t.constraint_loss, "%g") + ")" : ""));
  MapperTrainResult r;
  MatrixF x, target, z, y, dy, dz;
  ControlMapper::Work mapper_work;
  std::unique_ptr<Autoencoder::Workspace> decoder_work = ae.model->make_workspace();
  double sum_constraint = 0;  // this epoch's constraint costs
  LossParts vp;               // this epoch's validation parts
  TrainingLoop loop;
  loop.label = "mapper epoch";
  loop.epochs = t.epochs;
  loop.patience = t.patience;
  loop.batch = t.batch;
  loop.windows = train.windows;
  loop.begin_epoch = [&] { sum_constraint = 0; };
  loop.step = [&](const std::vector<int>& order, size_t first, int n) {
    gather_windows(train.inputs, train.length, order, first, n, x);
    gather_windows(train.targets, train.length, order, first, n, target);
    mapper.forward(x, n, z, mapper_work);
    ae.model->decode(z, n, y, *decoder_work, nullptr);  // frozen: inference mode
    double loss = nn::masked_mse_loss(y, target, loss_rows(train, order, first, n, t.mask_padding), dy);
    if (constrained) {
      double c = constraint_loss(y, order, first, n, train, ae.norm, t.constraint_weights, t.constraint_loss / n, &dy) / n;
      sum_constraint += c;
      loss += t.constraint_loss * c;
    }
    if (!std::isfinite(loss)) fail(Where{t.out.string(), 0, "train.lr"}, "training diverged (loss is not finite); lower the learning rate");
    ae.model->decode_input_gradient(dy, n, dz, *decoder_work);  // frozen: no gradients of its own
    for (auto* p : params) p->zero_grad();
    mapper.backward(dz, mapper_work);
    adam.step(params);
    return loss;
  };
  loop.validate = [&](double train_loss) {
    vp = val.windows ? validation_loss(mapper, *ae.model, val, ae.norm, t) : LossParts{train_loss, 0};
    return vp.total(t.constraint_loss);
  };
  loop.save_best = [&](const EpochRecord& e) {
    r.best_validation_mse = vp.mse;
    r.best_validation_constraint = vp.constraint;
    nlohmann::json info = t.info;
    info["epoch"] = e.epoch;
    info["validation_loss"] = e.validation;
    if (constrained) info["validation_parts"] = {{"mse", vp.mse}, {"constraint", vp.constraint}};
    info["windows"] = {{"train", train.windows}, {"validation", val.windows}};
    save_control_mapper(t.out, mapper, t.autoencoder, info);
  };
  const int steps = (train.windows + t.batch - 1) / t.batch;
  loop.end_epoch = [&](const EpochRecord& e) {
    char row[200];
    std::snprintf(row, sizeof row, "%d,%.6g,%.6g,%.1f,%.1f,%.6g,%.6g\n", e.epoch, e.train_loss, e.validation, e.seconds,
                  e.windows_per_second, sum_constraint / steps, vp.constraint);
    csv += row;
    write_file_atomic(csv_path, csv);
  };
  loop.status = [&](const EpochRecord& e) -> std::string {
    if (!constrained) return "";
    char row[200];
    std::snprintf(row, sizeof row, "train %.4f (costs %.3f)  val %.4f (costs %.3f)  best %.4f @%d  %.0f win/s", e.train_loss,
                  sum_constraint / steps, e.validation, vp.constraint, e.state->best, e.state->best_epoch, e.windows_per_second);
    return row;
  };
  static_cast<TrainingOutcome&>(r) = outcome_of(run_training_loop(loop, rng));
  return r;
}

}  // namespace strider
