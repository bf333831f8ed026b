#include "synth/synthesize.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/math.h"

namespace strider {

namespace {

}  // namespace

Pipeline load_pipeline(const std::filesystem::path& mapper, const std::filesystem::path& footsteps) {
  Pipeline p;
  p.mapper = load_control_mapper(mapper);
  p.autoencoder = load_model(p.mapper.autoencoder);
  p.name = p.autoencoder.model->kind();
  const ControlMapperConfig& c = p.mapper.mapper.config();
  if (c.latent != p.autoencoder.model->latent_channels() || c.stride != p.autoencoder.model->latent_stride())
    fail(Where{mapper.string(), 0, "__metadata__.autoencoder"},
         "the mapper's latent (" + std::to_string(c.latent) + " every " + std::to_string(c.stride) +
             " frames) does not fit " + p.mapper.autoencoder.string());
  p.footsteps = load_footstep_net(footsteps);
  return p;
}

MatrixF control_matrix(const ControlSignal& signal) {
  MatrixF m(signal.size(), 3);
  for (int t = 0; t < signal.size(); ++t) {
    auto v = to_feature_units(signal.frames[size_t(t)], signal.fps);
    for (int k = 0; k < 3; ++k) m(t, k) = float(v[size_t(k)]);
  }
  return m;
}

void place_start(Features& f, const ControlSignal& signal) {
  f.start_position = Vec3(signal.start_x, 0.0, signal.start_z);
  f.start_heading = signal.start_heading;
}

std::vector<int> window_starts(int frames, int window, int hop, int stride) {
  if (frames <= window) return {0};
  int count = (frames - window + hop - 1) / hop + 1;
  std::vector<int> starts;
  for (int k = 0; k < count; ++k) {
    double s = double(frames - window) * k / (count - 1);
    starts.push_back(int(std::lround(s / stride)) * stride);
  }
  return starts;
}

Synthesis synthesize(Pipeline& p, const MatrixF& control, const SynthesisOptions& o, const Contacts* given) {
  const int n = int(control.rows());
  if (n < 1 || control.cols() != 3) fail(Where{"", 0, "control"}, "expected at least one frame of (sideways, forward, turn)");
  if (o.window < 2 || o.hop < 1 || o.hop > o.window || o.overlap < 0 || 2 * o.overlap > o.window || o.phase < 0)
    fail(Where{"", 0, "synthesis options"}, "need 1 ≤ hop ≤ window and 0 ≤ overlap ≤ window / 2");
  Autoencoder& ae = *p.autoencoder.model;
  const int stride = ae.latent_stride();
  if (o.window % stride || o.hop % stride)
    fail(Where{"", 0, "synthesis options"}, "window and hop must be multiples of the latent stride " + std::to_string(stride));

  Synthesis out;
  out.footsteps = p.footsteps.predict(control);
  out.contacts = given ? *given : square_wave_contacts(out.footsteps, 0.0);
  if (int(out.contacts.size()) != n) fail(Where{"", 0, "contacts"}, "contact frames do not match the control");

  // Padded length: at least one window, a multiple of the stride; the tail
  // repeats the last frame, as the training windows do.
  // `phase` frames before the first repeat it, which shifts the window grid.
  const int lead = o.phase / stride * stride;
  int padded = std::max(n + lead, o.window);
  padded = (padded + stride - 1) / stride * stride;
  MatrixF rows = MatrixF::Zero(padded, kFeatures);
  for (int t = 0; t < padded; ++t) {
    int src = std::clamp(t - lead, 0, n - 1);
    for (int k = 0; k < 3; ++k) rows(t, kFeatVelX + k) = control(src, k);
    for (int j = 0; j < 4; ++j) rows(t, kFeatContacts + j) = out.contacts[size_t(src)][size_t(j)];
  }
  p.autoencoder.norm.apply(rows);
  MatrixF z, zw, y;
  p.mapper.mapper.forward(mapper_inputs(rows), 1, z);
  if (o.extra_latent_sigma > 0) {
    MatrixF raw = z;
    smooth_time(raw, 1, o.extra_latent_sigma / stride, z);
  }

  out.window_starts = window_starts(padded, o.window, o.hop, stride);
  const int windows = int(out.window_starts.size()), steps = o.window / stride;
  zw.resize(Eigen::Index(windows) * steps, z.cols());
  for (int w = 0; w < windows; ++w)
    zw.middleRows(Eigen::Index(w) * steps, steps) = z.middleRows(out.window_starts[size_t(w)] / stride, steps);
  ae.decode(zw, windows, y, nullptr);
  p.autoencoder.norm.invert(y);

  std::vector<double> acc(size_t(padded) * kFeatures, 0.0), weight(size_t(padded), 0.0);
  for (int w = 0; w < windows; ++w) {
    const int s = out.window_starts[size_t(w)], e = s + o.window;
    for (int t = s; t < e; ++t) {
      double wt = 1;
      if (o.overlap > 0) {
        if (w > 0) wt *= smoothstep((t - s + 0.5) / o.overlap);
        if (w + 1 < windows) wt *= smoothstep((e - t - 0.5) / o.overlap);
      }
      const float* src = y.row(Eigen::Index(w) * o.window + (t - s)).data();
      double* dst = acc.data() + size_t(t) * kFeatures;
      for (int k = 0; k < kFeatures; ++k) dst[k] += wt * src[k];
      weight[size_t(t)] += wt;
    }
    if (w + 1 < windows) {
      // Where the two windows mix; for hard cuts, the frames around the cut.
      int next = out.window_starts[size_t(w) + 1];
      int a = o.overlap > 0 ? next : next - 2, b = o.overlap > 0 ? e : next + 2;
      a -= lead;
      b -= lead;
      if (a < n && b > 0) out.blends.push_back({std::max(a, 0), std::min(b, n)});
    }
  }
  if (o.overlap == 0) {
    // Hard cuts: each frame comes from the last window that covers it.
    std::fill(acc.begin(), acc.end(), 0.0);
    for (int w = 0; w < windows; ++w) {
      const int s = out.window_starts[size_t(w)];
      for (int t = s; t < s + o.window; ++t)
        for (int k = 0; k < kFeatures; ++k) acc[size_t(t) * kFeatures + k] = y(Eigen::Index(w) * o.window + (t - s), k);
    }
    std::fill(weight.begin(), weight.end(), 1.0);
  }

  Features& f = out.features;
  f.fps = 60;
  f.values.assign(size_t(n) * kFeatures, 0.0);
  for (int t = 0; t < n; ++t) {
    double* row = f.row(t);
    const size_t at = size_t(t + lead);
    for (int k = 0; k < kFeatures; ++k) row[k] = acc[at * kFeatures + k] / weight[at];
    row[0] = row[1] = row[2] = 0;
    for (int k = 0; k < 3; ++k) row[kFeatVelX + k] = control(t, k);
    for (int j = 0; j < 4; ++j) row[kFeatContacts + j] = out.contacts[size_t(t)][size_t(j)];
  }
  return out;
}

}  // namespace strider
