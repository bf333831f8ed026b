#include "synth/footstep_net.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "core/error.h"
#include "core/files.h"
#include "core/log.h"
#include "core/safetensors.h"
#include "nn/activations.h"
#include "nn/adam.h"
#include "nn/loss.h"
#include "synth/training_loop.h"
#include "synth/weights_file.h"

namespace strider {

namespace {
constexpr int kWindow = 240, kStride = 120;

// Stacks per-clip rows into windows of kWindow frames (tails padded with the last row).
MatrixF windows_of(const std::vector<MatrixF>& clips, int* count) {
  std::vector<std::pair<size_t, int>> starts;
  for (size_t c = 0; c < clips.size(); ++c)
    for (int s = 0;; s += kStride) {
      starts.push_back({c, s});
      if (s + kWindow >= clips[c].rows()) break;
    }
  *count = int(starts.size());
  if (clips.empty()) return MatrixF();
  MatrixF out(Eigen::Index(starts.size()) * kWindow, clips[0].cols());
  for (size_t w = 0; w < starts.size(); ++w)
    for (int t = 0; t < kWindow; ++t) {
      const MatrixF& m = clips[starts[w].first];
      out.row(Eigen::Index(w) * kWindow + t) = m.row(std::min<Eigen::Index>(starts[w].second + t, m.rows() - 1));
    }
  return out;
}
}  // namespace

FootstepNet::FootstepNet(FootstepNetConfig c) : c_(c), c1_("conv1", 3, c.hidden, c.width1), c2_("conv2", c.hidden, 5, c.width2) {}

void FootstepNet::init(uint64_t seed) {
  std::mt19937_64 rng(seed);
  c1_.init(rng);
  c2_.init(rng);
}

nlohmann::json FootstepNet::config() const {
  return {{"kind", "footstepnet"}, {"hidden", c_.hidden}, {"width1", c_.width1}, {"width2", c_.width2}};
}

void FootstepNet::forward(const MatrixF& x, int batch, MatrixF& y, Work& w) const {
  c1_.forward(x, batch, w.h, w.c1);
  nn::relu_forward(w.h, w.a);
  c2_.forward(w.a, batch, y, w.c2);
}

void FootstepNet::backward(const MatrixF& dy, int batch, Work& w) {
  c2_.backward(dy, batch, &w.da, w.c2);
  nn::relu_backward(w.h, w.da, w.dh);
  c1_.backward(w.dh, batch, nullptr, w.c1);
}

FootstepParams FootstepNet::predict(const MatrixF& control) const {
  MatrixF x = control, y;
  in_norm.apply(x);
  Work w;
  forward(x, 1, y, w);
  out_norm.invert(y);
  FootstepParams p;
  p.frames.resize(size_t(y.rows()));
  for (Eigen::Index t = 0; t < y.rows(); ++t)
    for (int k = 0; k < 5; ++k) p.frames[size_t(t)][size_t(k)] = double(y(t, k));
  for (auto& f : p.frames) f[4] = std::max(0.0, f[4]);  // the phase never runs backward
  return p;
}

MatrixF control_rows(const Features& f) {
  MatrixF m(f.frames(), 3);
  for (int t = 0; t < f.frames(); ++t)
    for (int k = 0; k < 3; ++k) m(t, k) = float(f.row(t)[kFeatVelX + k]);
  return m;
}

MatrixF footstep_rows(const Features& f, const FootstepOptions& o) {
  FootstepParams p = footstep_params(feature_contacts(f), o);
  MatrixF m(f.frames(), 5);
  for (int t = 0; t < f.frames(); ++t)
    for (int k = 0; k < 5; ++k) m(t, k) = float(p.frames[size_t(t)][size_t(k)]);
  return m;
}

double footstep_net_agreement(const FootstepNet& net, const std::vector<DatasetClip>& clips, const Split& split, const std::string& role,
                              long* frames) {
  double same = 0;
  long total = 0;
  for (auto& clip : clips) {
    if (split.role(clip.subject) != role) continue;
    Contacts c = feature_contacts(clip.features);
    FootstepParams p = net.predict(control_rows(clip.features));
    same += contact_agreement(square_wave_contacts(p, best_phase(p, c)), c) * double(c.size());
    total += long(c.size());
  }
  if (frames) *frames = total;
  return total ? same / double(total) : 0;
}

void save_footstep_net(const std::filesystem::path& path, FootstepNet& net, const nlohmann::json& info) {
  SafeTensors st = weights_tensors(kFootstepFileFormat, net.params(), net.config(), info);
  st.tensors["norm.control.mean"] = st_float32(net.in_norm.mean, {3});
  st.tensors["norm.control.std"] = st_float32(net.in_norm.std, {3});
  st.tensors["norm.footsteps.mean"] = st_float32(net.out_norm.mean, {5});
  st.tensors["norm.footsteps.std"] = st_float32(net.out_norm.std, {5});
  write_safetensors(path, st);
}

FootstepNet load_footstep_net(const std::filesystem::path& path) {
  const std::string ctx = path.string();
  SafeTensors st = read_weights_file(path, kFootstepFileFormat, "a FootstepNet weights file");
  const nlohmann::json c = metadata_json(st, "config", ctx);
  const FootstepNetConfig d;
  FootstepNet net({config_int(c, "hidden", d.hidden, 1, 4096, ctx), config_int(c, "width1", d.width1, 1, 1023, ctx),
                   config_int(c, "width2", d.width2, 1, 1023, ctx)});
  read_params(st, net.params(), ctx);
  net.in_norm = {st.floats("norm.control.mean", ctx, {3}), st.floats("norm.control.std", ctx, {3})};
  net.out_norm = {st.floats("norm.footsteps.mean", ctx, {5}), st.floats("norm.footsteps.std", ctx, {5})};
  return net;
}

FootstepTrainResult train_footstep_net(const std::vector<DatasetClip>& clips, const Split& split, const FootstepTraining& t) {
  std::vector<MatrixF> xs[2], ys[2];  // 0 train, 1 validation
  for (auto& clip : clips) {
    std::string role = split.role(clip.subject);
    if (role == "test" || clip.features.frames() < 60) continue;
    int k = role == "train" ? 0 : 1;
    xs[k].push_back(control_rows(clip.features));
    ys[k].push_back(footstep_rows(clip.features));
  }
  int n[2], n_check;
  MatrixF x[2], y[2];
  for (int k = 0; k < 2; ++k) {
    x[k] = windows_of(xs[k], &n[k]);
    y[k] = windows_of(ys[k], &n_check);
  }
  if (n[0] == 0) fail(Where{"", 0, "train.data"}, "no training clips for the footstep network");
  FootstepNet net(t.config);
  net.init(t.seed);
  net.in_norm.fit(x[0]);
  net.out_norm.fit(y[0]);
  for (int k = 0; k < 2; ++k) {
    if (n[k] == 0) continue;
    net.in_norm.apply(x[k]);
    net.out_norm.apply(y[k]);
  }
  nn::Adam<float> adam({t.lr, 0.9, 0.999, 1e-8, 0, 1.0});
  std::mt19937_64 rng(t.seed + 17);
  FootstepTrainResult r;
  std::filesystem::path log = t.out;
  log.replace_extension(".csv");
  std::string csv = "epoch,train_loss,validation_loss\n";
  MatrixF xb, yb, pred, dy;
  FootstepNet::Work work;
  TrainingLoop loop;
  loop.label = "footstep epoch";
  loop.epochs = t.epochs;
  loop.patience = t.patience;
  loop.batch = t.batch;
  loop.windows = n[0];
  loop.step = [&](const std::vector<int>& order, size_t first, int count) {
    gather_windows(x[0], kWindow, order, first, count, xb);
    gather_windows(y[0], kWindow, order, first, count, yb);
    for (auto* p : net.params()) p->zero_grad();
    net.forward(xb, count, pred, work);
    double loss = nn::mse_loss(pred, yb, dy);
    net.backward(dy, count, work);
    adam.step(net.params());
    return loss;
  };
  loop.validate = [&](double train_loss) {
    if (n[1] == 0) return train_loss;
    net.forward(x[1], n[1], pred, work);
    return double((pred - y[1]).squaredNorm()) / double(pred.size());
  };
  loop.save_best = [&](const EpochRecord& e) {
    nlohmann::json info = t.info;
    info["epoch"] = e.epoch;
    info["validation_loss"] = e.validation;
    info["windows"] = {{"train", n[0]}, {"validation", n[1]}};
    save_footstep_net(t.out, net, info);
  };
  loop.end_epoch = [&](const EpochRecord& e) {
    csv += std::to_string(e.epoch) + "," + std::to_string(e.train_loss) + "," + std::to_string(e.validation) + "\n";
    write_file_atomic(log, csv);
  };
  static_cast<TrainingOutcome&>(r) = outcome_of(run_training_loop(loop, rng));
  return r;
}

}  // namespace strider
