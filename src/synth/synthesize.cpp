#include "synth/synthesize.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>

#include "core/check.h"
#include "core/error.h"
#include "core/math.h"
#include "core/parallel.h"
#include "nn/adam.h"
#include "synth/model_registry.h"

namespace strider {

Contacts footstep_contacts(const FootstepParams& footsteps, const MatrixF& control, const SynthesisOptions& o) {
  const double phase0 = o.phase_from_control ? gait_phase_from_control(control, footsteps, o.gait_phase).phase0 : 0.0;
  return square_wave_contacts(footsteps, phase0);
}

double refinement_prior(const std::string& kind, const ConstrainOptions& o) {
  if (o.prior) return *o.prior;
  const ModelKind* k = find_model_kind(kind);
  STRIDER_CHECK(k != nullptr, "a pipeline's autoencoder is a registered kind");
  return k->refinement_prior;
}

namespace {

// Per window w and frame t of it, the weight of its decoded row in the
// blended frame (rows w·window + t): smoothstep ramps over `overlap` frames
// at inner edges, normalized to sum 1 per frame; with no overlap, 1 for the
// last window covering the frame (hard cuts).
std::vector<float> blend_coefficients(const std::vector<int>& starts, int window, int overlap, int padded) {
  const int windows = int(starts.size());
  std::vector<double> raw(size_t(windows) * size_t(window), 0.0), total(size_t(padded), 0.0);
  std::vector<int> last(size_t(padded), -1);
  for (int w = 0; w < windows; ++w) {
    const int s = starts[size_t(w)], e = s + window;
    for (int t = s; t < e; ++t) {
      double wt = 1;
      if (overlap > 0) {
        if (w > 0) wt *= smoothstep((t - s + 0.5) / overlap);
        if (w + 1 < windows) wt *= smoothstep((e - t - 0.5) / overlap);
      }
      raw[size_t(w) * size_t(window) + size_t(t - s)] = wt;
      total[size_t(t)] += wt;
      last[size_t(t)] = w;
    }
  }
  std::vector<float> c(raw.size(), 0.f);
  for (int w = 0; w < windows; ++w)
    for (int i = 0; i < window; ++i) {
      const int t = starts[size_t(w)] + i;
      const size_t k = size_t(w) * size_t(window) + size_t(i);
      c[k] = overlap > 0 ? float(raw[k] / total[size_t(t)]) : float(last[size_t(t)] == w);
    }
  return c;
}

// The frozen decoder over the window grid: latent sequence (padded/stride,
// latent) → blended raw features (padded, 73), and the adjoint of the same.
// Each window decodes on its own workspace and the windows run in parallel:
// a refinement is thousands of products, and on a contended machine one
// join per window beats one per product (issue 14, docs/threads.md). A
// window's bits do not depend on which thread takes it (test
// Synthesis.RefinedWindowsGiveTheSameBitsOnAnyThreadCount); they differ in
// the last bits (about 1e-6 of a feature) from decoding the windows as one
// batch, whose products cut their rows into blocks that straddle windows.
struct WindowDecoder {
  const Autoencoder& ae;
  const Normalization& norm;
  const std::vector<int>& starts;
  int window, stride;
  std::vector<float> coef;
  std::vector<std::unique_ptr<Autoencoder::Workspace>>& ws;  // one per window, grown as needed
  struct Window { MatrixF z, y, dy, dz; };
  std::vector<Window> w;

  int windows() const { return int(starts.size()); }
  void each_window(const std::function<void(int)>& f) {
    while (ws.size() < starts.size()) ws.push_back(ae.make_workspace());
    w.resize(starts.size());
    parallel_for(windows(), 1, [&](long w0, long w1) {
      for (long k = w0; k < w1; ++k) f(int(k));
    });
  }

  void decode(const MatrixF& z, MatrixF& seq) {
    const int steps = window / stride;
    each_window([&](int k) {
      w[size_t(k)].z = z.middleRows(starts[size_t(k)] / stride, steps);
      ae.decode(w[size_t(k)].z, 1, w[size_t(k)].y, *ws[size_t(k)], nullptr);
    });
    seq = MatrixF::Zero(z.rows() * stride, kFeatures);
    for (int k = 0; k < windows(); ++k) {
      MatrixF raw = w[size_t(k)].y;
      norm.invert(raw);
      for (int i = 0; i < window; ++i) {
        const float c = coef[size_t(k) * size_t(window) + size_t(i)];
        if (c != 0.f) seq.row(starts[size_t(k)] + i) += c * raw.row(i);
      }
    }
  }
  // After decode: d cost / d seq (raw units) → d cost / d z.
  void backward(const MatrixF& dseq, MatrixF& dz) {
    const int steps = window / stride;
    each_window([&](int k) {
      Window& x = w[size_t(k)];
      x.dy.resize(x.y.rows(), x.y.cols());
      for (int i = 0; i < window; ++i) {
        const float c = coef[size_t(k) * size_t(window) + size_t(i)];
        for (Eigen::Index j = 0; j < x.y.cols(); ++j) x.dy(i, j) = c * dseq(starts[size_t(k)] + i, j) * norm.std[size_t(j)];
      }
      ae.decode_input_gradient(x.dy, 1, x.dz, *ws[size_t(k)]);
    });
    dz = MatrixF::Zero(Eigen::Index(dseq.rows() / stride), w[0].dz.cols());
    for (int k = 0; k < windows(); ++k) dz.middleRows(starts[size_t(k)] / stride, steps) += w[size_t(k)].dz;
  }
};

// The low-pass of step 6 (synthesize.h) on the hips' root-local x and z (columns 3, 5).
void filter_hips_jitter(MatrixF& seq, double sigma) {
  if (sigma <= 0) return;
  MatrixF h(seq.rows(), 2), smooth;
  h.col(0) = seq.col(3 + 3 * kHips);
  h.col(1) = seq.col(5 + 3 * kHips);
  smooth_time(h, 1, sigma, smooth);
  seq.col(3 + 3 * kHips) = smooth.col(0);
  seq.col(5 + 3 * kHips) = smooth.col(1);
}

// Adam through the decoder (synthesize.h step 5) on an offset δ that passes
// the mapper's own low-pass: z = z_mapper + G_σ δ. Updates to a per-frame
// latent are otherwise free to jitter from frame to frame, and the decoder
// turns that jitter into joint acceleration and velocity error. The prior
// is on the smoothed offset. Costs count frames [lead, lead + n) of the
// padded timeline. `seq` comes in as the decode of z (the decoder's caches
// still hold it) and goes out as the decode of the refined z.
// The result is the best latent visited, not the last: the skate term's
// planted set changes as feet cross 5 cm, so the cost is not smooth and Adam
// does not descend it monotonically (on 39_06 it fell from 623 to 158 by
// step 15 and was back at 282 at step 40; docs/synthesis.md).
void refine_latent(WindowDecoder& dec, MatrixF& z, int lead, int n, const ConstraintTargets& targets, const ConstrainOptions& o,
                   double prior_weight, const std::vector<double>& sigma, bool non_negative, ConstraintTerms& before,
                   ConstraintTerms& after, MatrixF& seq) {
  nn::Param<float> offset("latent offset", z.rows(), z.cols());
  const MatrixF z0 = z;
  nn::Adam<float> adam(nn::AdamConfig{o.step});
  MatrixF grad, dseq, dz, smoothed, current = z0, best_z, best_seq;
  double best_total = 0;
  const double prior = prior_weight / double(z.rows());
  for (int it = 0; it <= o.iterations; ++it) {
    if (it > 0) dec.decode(current, seq);
    ConstraintTerms terms = constraint_cost(seq.middleRows(lead, n), targets, o.weights, &grad);
    if (it == 0) before = terms;
    const double total = terms.total(o.weights) + prior * double((current - z0).squaredNorm());
    if (it == 0 || total < best_total) {
      best_total = total;
      after = terms;
      best_z = current;
      best_seq = seq;
    }
    if (it == o.iterations) break;
    dseq = MatrixF::Zero(seq.rows(), seq.cols());
    dseq.middleRows(lead, n) = grad;
    dec.backward(dseq, dz);
    dz += float(2 * prior) * (current - z0);
    if (!sigma.empty())
      smooth_rows_backward(dz, sigma, offset.grad);
    else
      offset.grad = dz;
    adam.step({&offset});
    if (!sigma.empty())
      smooth_rows(offset.value, sigma, smoothed);
    else
      smoothed = offset.value;
    current = z0 + smoothed;
    if (non_negative) current = current.cwiseMax(0.f);
  }
  z = std::move(best_z);
  seq = std::move(best_seq);
}

}  // namespace

std::unique_ptr<SynthesisWork> SynthesisWorkPool::take(const Autoencoder& model) {
  {
    std::lock_guard lock(mutex_);
    if (!free_.empty()) {
      std::unique_ptr<SynthesisWork> w = std::move(free_.back());
      free_.pop_back();
      return w;
    }
  }
  auto w = std::make_unique<SynthesisWork>();
  w->decoders.push_back(model.make_workspace());
  return w;
}

void SynthesisWorkPool::give_back(std::unique_ptr<SynthesisWork> work) {
  std::lock_guard lock(mutex_);
  free_.push_back(std::move(work));
}

Pipeline load_pipeline(const std::filesystem::path& mapper, const std::filesystem::path& footsteps) {
  Pipeline p;
  p.mapper = load_control_mapper(mapper);
  p.autoencoder = load_model(p.mapper.autoencoder);
  p.name = p.autoencoder.model->kind();
  const ControlMapperConfig& c = p.mapper.mapper.config();
  if (c.latent != p.autoencoder.model->latent_channels() || c.stride != p.autoencoder.model->latent_stride())
    fail(Where{mapper.string(), 0, "__metadata__.autoencoder"}, "the mapper's latent (" + std::to_string(c.latent) + " every " +
                                                                    std::to_string(c.stride) + " frames) does not fit " +
                                                                    p.mapper.autoencoder.string());
  p.footsteps = load_footstep_net(footsteps);
  p.source = mapper;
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

Synthesis synthesize(const Pipeline& p, const MatrixF& control, const SynthesisOptions& o, const Contacts* given) {
  const int n = int(control.rows());
  STRIDER_CHECK(control.cols() == 3, "control rows are (sideways, forward, turn)");
  if (n < 1) fail(Where{"", 0, "control"}, "expected at least one frame of (sideways, forward, turn)");
  if (o.window < 2 || o.hop < 1 || o.hop > o.window || o.overlap < 0 || 2 * o.overlap > o.window || o.phase < 0)
    fail(Where{"", 0, "synthesis options"}, "need 1 ≤ hop ≤ window and 0 ≤ overlap ≤ window / 2");
  const Autoencoder& ae = *p.autoencoder.model;
  const int stride = ae.latent_stride();
  if (o.window % stride || o.hop % stride)
    fail(Where{"", 0, "synthesis options"}, "window and hop must be multiples of the latent stride " + std::to_string(stride));

  Synthesis out;
  out.footsteps = p.footsteps.predict(control);
  out.contacts = given ? *given : footstep_contacts(out.footsteps, control, o);
  STRIDER_CHECK(int(out.contacts.size()) == n, "one contact frame per control frame");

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
  const MatrixF padded_control = rows.middleCols(kFeatVelX, 3);
  p.autoencoder.norm.apply(rows);
  MatrixF z;
  // Returned to the pool when this call ends, however it ends.
  auto give_back = [&p](SynthesisWork* w) { p.work->give_back(std::unique_ptr<SynthesisWork>(w)); };
  std::unique_ptr<SynthesisWork, decltype(give_back)> work(p.work->take(ae).release(), give_back);
  // The mapper's low-pass, narrower where the request runs (latent_lowpass.h).
  const ControlMapperConfig& mc = p.mapper.mapper.config();
  std::vector<double> sigma;  // per latent step; empty: the mapper has no low-pass
  if (mc.latent_sigma > 0) sigma = pace_scaled_sigma(padded_control, padded / stride, stride, mc.latent_sigma, o.latent_pace);
  p.mapper.mapper.forward(mapper_inputs(rows), 1, z, work->mapper, sigma.empty() ? nullptr : &sigma);
  if (o.extra_latent_sigma > 0) {
    MatrixF raw = z;
    smooth_time(raw, 1, o.extra_latent_sigma / stride, z);
  }

  out.window_starts = window_starts(padded, o.window, o.hop, stride);
  const int windows = int(out.window_starts.size());
  for (int w = 0; w + 1 < windows; ++w) {
    // Where two windows mix; for hard cuts, the frames around the cut.
    int next = out.window_starts[size_t(w) + 1], e = out.window_starts[size_t(w)] + o.window;
    int a = (o.overlap > 0 ? next : next - 2) - lead, b = (o.overlap > 0 ? e : next + 2) - lead;
    if (a < n && b > 0) out.blends.push_back({std::max(a, 0), std::min(b, n)});
  }
  WindowDecoder dec{ae,
                    p.autoencoder.norm,
                    out.window_starts,
                    o.window,
                    stride,
                    blend_coefficients(out.window_starts, o.window, o.overlap, padded),
                    work->decoders,
                    {}};
  MatrixF seq;
  auto t0 = std::chrono::steady_clock::now();
  dec.decode(z, seq);
  out.decode_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (o.constrain.enabled && o.constrain.iterations > 0) {
    auto t1 = std::chrono::steady_clock::now();
    const Normalization& norm = p.autoencoder.norm;
    // The costs see the request as the mapper does, saturated at the
    // training range: feet cannot stay planted under a root that moves 40 m/s,
    // and chasing that would tear the body apart (the root itself stays the
    // request, step 6).
    MatrixF bounded = control;
    std::vector<uint8_t> trusted(size_t(n), 1);
    for (Eigen::Index t = 0; t < bounded.rows(); ++t)
      for (int k = 0; k < 3; ++k) {
        const float m = norm.mean[size_t(kFeatVelX + k)], sd = norm.std[size_t(kFeatVelX + k)];
        const float v = bounded(t, k);
        bounded(t, k) = std::clamp(v, m - kMapperControlLimit * sd, m + kMapperControlLimit * sd);
        if (!(bounded(t, k) == v)) trusted[size_t(t)] = 0;  // saturated (NaN compares false)
      }
    ConstraintTargets targets = constraint_targets(bounded, out.contacts, {norm.std[kFeatVelX], norm.std[kFeatVelZ], norm.std[kFeatYaw]});
    targets.trusted = std::move(trusted);
    targets.bone_cm = median_bone_lengths(seq.middleRows(lead, n));
    refine_latent(dec, z, lead, n, targets, o.constrain, refinement_prior(ae.kind(), o.constrain),
                  o.constrain.smooth ? sigma : std::vector<double>{}, mc.relu_output, out.before, out.after, seq);
    out.refine_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
  }

  filter_hips_jitter(seq, o.hips_sigma);
  // Finite weights (load checks them) can still overflow; a NaN body must
  // not reach foot locking, the renderer or a file.
  for (int t = 0; t < n; ++t)
    for (int k = 3; k < kFeatVelX; ++k)
      if (!std::isfinite(seq(t + lead, k)))
        fail(Where{p.source.string(), 0, "synthesis"}, "the " + p.name + " decoder produced a non-finite value at frame " +
                                                           std::to_string(t) + " (feature " + std::to_string(k) +
                                                           "): its weights overflow on this request; retrain or use another model");

  Features& f = out.features;
  f.fps = 60;
  f.values.assign(size_t(n) * kFeatures, 0.0);
  for (int t = 0; t < n; ++t) {
    double* row = f.row(t);
    const size_t at = size_t(t + lead);
    for (int k = 0; k < kFeatures; ++k) row[k] = seq(Eigen::Index(at), k);
    row[0] = row[1] = row[2] = 0;
    for (int k = 0; k < 3; ++k) row[kFeatVelX + k] = control(t, k);
    for (int j = 0; j < 4; ++j) row[kFeatContacts + j] = out.contacts[size_t(t)][size_t(j)];
  }
  return out;
}

}  // namespace strider
