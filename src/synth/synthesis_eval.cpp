#include "synth/synthesis_eval.h"

#include <chrono>
#include <cmath>

#include "core/log.h"
#include "core/math.h"
#include "motion/features.h"
#include "synth/footstep_net.h"
#include "synth/motion_content.h"

namespace strider {

namespace {
constexpr double kDeg = 180.0 / kPi;

}  // namespace

MatrixF achieved_control(const Features& f) {
  Features again = compute_features(integrate_features(f));
  MatrixF c(again.frames(), 3);
  for (int t = 0; t < again.frames(); ++t)
    for (int k = 0; k < 3; ++k) c(t, k) = float(again.row(t)[kFeatVelX + k]);
  return c;
}

ControlFollowing control_following(const Features& f, const MatrixF& requested) {
  MatrixF got = achieved_control(f);
  double sq[3] = {0, 0, 0};
  const Eigen::Index n = std::min(got.rows(), requested.rows());
  for (Eigen::Index t = 0; t < n; ++t)
    for (int k = 0; k < 3; ++k) sq[k] += std::pow(double(got(t, k) - requested(t, k)), 2);
  auto rms = [&](int k) { return n ? std::sqrt(sq[k] / double(n)) : 0.0; };
  return {rms(0) * kFeatureFps * kCm, rms(1) * kFeatureFps * kCm, rms(2) * kFeatureFps * kDeg};
}

void SeamSums::add(const Features& seamed, const std::vector<std::pair<int, int>>& blends, const Features& reference,
                   const std::vector<std::pair<int, int>>& reference_blends) {
  const int n = std::min(seamed.frames(), reference.frames());
  std::vector<uint8_t> at(size_t(n), 0);
  for (auto [a, b] : blends)
    for (int t = std::max(a, 0); t < std::min(b, n); ++t) at[size_t(t)] = 1;
  for (auto [a, b] : reference_blends)
    for (int t = std::max(a, 0); t < std::min(b, n); ++t) at[size_t(t)] = 0;  // a seam in both: no comparison
  auto smoothness = [](const Features& f, int t, double& acc, double& msd) {
    acc = msd = 0;
    for (int j = 0; j < kJoints; ++j) {
      double a2 = 0, d2 = 0;
      for (int k = 0; k < 3; ++k) {
        int c = 3 + 3 * j + k;
        double a = f.row(t + 1)[c] - 2 * f.row(t)[c] + f.row(t - 1)[c], d = f.row(t + 1)[c] - f.row(t)[c];
        a2 += a * a;
        d2 += d * d;
      }
      acc += std::sqrt(a2) * kCm / kJoints;
      msd += d2 * kCm * kCm / kJoints;
    }
  };
  for (int t = 1; t + 1 < n; ++t) {
    if (!at[size_t(t)]) continue;
    double a, m;
    smoothness(seamed, t, a, m);
    accel[1] += a;
    msd[1] += m;
    smoothness(reference, t, a, m);
    accel[0] += a;
    msd[0] += m;
    ++frames;
  }
}

SeamRatio SeamSums::ratio() const {
  SeamRatio r;
  r.boundary_frames = frames;
  if (frames == 0 || accel[0] == 0 || msd[0] == 0) return r;
  r.accel = accel[1] / accel[0];
  r.msd = msd[1] / msd[0];
  return r;
}

WindowSet whole_clip_windows(const std::vector<Features>& clips, int length) {
  WindowSet w;
  w.length = length;
  w.data.resize(Eigen::Index(clips.size()) * length, kFeatures);
  for (size_t c = 0; c < clips.size(); ++c) {
    const Features& f = clips[c];
    for (int t = 0; t < length; ++t) {
      const double* row = f.row(std::min(t, f.frames() - 1));
      for (int k = 0; k < kFeatures; ++k) w.data(Eigen::Index(c) * length + t, k) = float(row[k]);
    }
    w.clip.push_back(int(c));
    w.start.push_back(0);
    w.valid.push_back(std::min(f.frames(), length));
  }
  return w;
}

SynthesisEval evaluate_truth(const std::vector<DatasetClip>& truth) {
  SynthesisEval e;
  e.name = "truth";
  e.label = "ground truth";
  std::vector<Features> fs;
  int length = 0;
  for (auto& c : truth) {
    fs.push_back(c.features);
    length = std::max(length, c.features.frames());
  }
  e.motion = reference_metrics(whole_clip_windows(fs, length));
  for (size_t i = 0; i < truth.size(); ++i)
    e.per_clip.push_back({truth[i].name, reference_metrics(whole_clip_windows({fs[i]}, fs[i].frames())), {}, content_group(truth[i])});
  e.clips = fs;
  return e;
}

namespace {

// What a synthesizer made of the evaluation: each clip's features (start not
// yet placed) and the two long syntheses whose seams are compared.
struct Syntheses {
  std::vector<Features> clips;
  Synthesis seamed, shifted;
  double seconds = 0;  // the clips' synthesis time
};

Syntheses synthesize_clips(const Synthesizer& synth, const std::vector<DatasetClip>& truth, const SynthesisOptions& o) {
  Syntheses out;
  std::vector<MatrixF> controls;
  long frames = 0;
  for (auto& c : truth) {
    controls.push_back(control_rows(c.features));
    auto t0 = std::chrono::steady_clock::now();
    Synthesis s = synth.synthesize(controls.back(), o);
    out.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.clips.push_back(std::move(s.features));
    frames += c.features.frames();
  }
  // Seams: one long synthesis from every clip's control in a row (held-out
  // clips are mostly shorter than one window, which has no seams).
  MatrixF all(frames, 3);
  Eigen::Index at = 0;
  for (const MatrixF& m : controls) {
    all.middleRows(at, m.rows()) = m;
    at += m.rows();
  }
  SynthesisOptions shifted = o;
  shifted.phase = o.hop / 2;
  out.seamed = synth.synthesize(all, o);
  out.shifted = synth.synthesize(all, shifted);
  return out;
}

// The same syntheses with their feet locked, as SynthesisOptions::lock_feet
// would have left them.
Syntheses with_locked_feet(Syntheses s) {
  for (Features& f : s.clips) {
    auto t0 = std::chrono::steady_clock::now();
    lock_synthesized_feet(f);
    s.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  lock_synthesized_feet(s.seamed.features);
  lock_synthesized_feet(s.shifted.features);
  return s;
}

SynthesisEval score(const Synthesizer& synth, const SynthesisOptions& o, bool locked, const std::vector<DatasetClip>& truth,
                    Syntheses s, const Normalization& norm) {
  SynthesisEval e;
  const bool raw = synth.kind() != "nn" && !o.constrain.enabled;
  e.name = synth.kind() + (raw ? "-raw" : "") + (locked ? "+lock" : "");
  e.label = synth.label() + (raw ? " unconstrained" : "") + (locked ? " + foot locking" : "");
  int length = 0;
  long frames = 0;
  double following[3] = {0, 0, 0};
  for (size_t i = 0; i < truth.size(); ++i) {
    const DatasetClip& c = truth[i];
    Features& f = s.clips[i];
    f.start_position = c.features.start_position;
    f.start_heading = c.features.start_heading;
    MatrixF control = control_rows(c.features);
    ControlFollowing cf = control_following(f, control);
    e.per_clip.push_back({c.name,
                          motion_metrics(whole_clip_windows({c.features}, c.features.frames()),
                                         whole_clip_windows({f}, c.features.frames()).data, norm),
                          cf, content_group(c)});
    // Frame-weighted mean square over clips.
    const int n = c.features.frames();
    following[0] += cf.sideways_cm_s * cf.sideways_cm_s * n;
    following[1] += cf.forward_cm_s * cf.forward_cm_s * n;
    following[2] += cf.turn_deg_s * cf.turn_deg_s * n;
    frames += n;
    length = std::max(length, n);
  }
  std::vector<Features> truth_fs;
  for (auto& c : truth) truth_fs.push_back(c.features);
  e.motion = motion_metrics(whole_clip_windows(truth_fs, length), whole_clip_windows(s.clips, length).data, norm);
  e.control = {std::sqrt(following[0] / frames), std::sqrt(following[1] / frames), std::sqrt(following[2] / frames)};
  const Synthesis &a = s.seamed, &b = s.shifted;
  if (!a.blends.empty()) {
    SeamSums seams;
    seams.add(a.features, a.blends, b.features, b.blends);
    seams.add(b.features, b.blends, a.features, a.blends);
    e.seams = seams.ratio();
    e.has_seams = true;
  }
  e.ms_per_10s = frames ? s.seconds * 1000 / (double(frames) / 600.0) : 0;
  e.clips = std::move(s.clips);
  return e;
}

}  // namespace

SynthesisEval subset_of(const SynthesisEval& e, const std::vector<DatasetClip>& truth, const std::vector<int>& which,
                        const Normalization& norm) {
  SynthesisEval out;
  out.name = e.name;
  out.label = e.label;
  std::vector<Features> truth_fs, made;
  int length = 0;
  long frames = 0;
  double following[3] = {0, 0, 0};
  for (int i : which) {
    const Features& t = truth[size_t(i)].features;
    truth_fs.push_back(t);
    made.push_back(e.clips[size_t(i)]);
    out.per_clip.push_back(e.per_clip[size_t(i)]);
    const ControlFollowing& cf = e.per_clip[size_t(i)].control;
    const int n = t.frames();
    following[0] += cf.sideways_cm_s * cf.sideways_cm_s * n;
    following[1] += cf.forward_cm_s * cf.forward_cm_s * n;
    following[2] += cf.turn_deg_s * cf.turn_deg_s * n;
    frames += n;
    length = std::max(length, n);
  }
  if (which.empty()) return out;
  const WindowSet windows = whole_clip_windows(truth_fs, length);
  out.motion = e.name == "truth" ? reference_metrics(windows) : motion_metrics(windows, whole_clip_windows(made, length).data, norm);
  out.control = {std::sqrt(following[0] / frames), std::sqrt(following[1] / frames), std::sqrt(following[2] / frames)};
  out.clips = std::move(made);
  return out;
}

SynthesisEval evaluate_synthesizer(const Synthesizer& synth, const std::vector<DatasetClip>& truth, const Normalization& norm,
                                   const SynthesisOptions& o) {
  return score(synth, o, o.lock_feet, truth, synthesize_clips(synth, truth, o), norm);
}

std::pair<SynthesisEval, SynthesisEval> evaluate_synthesizer_and_locked(const Synthesizer& synth,
                                                                        const std::vector<DatasetClip>& truth,
                                                                        const Normalization& norm, const SynthesisOptions& options) {
  SynthesisOptions o = options;
  o.lock_feet = false;
  Syntheses made = synthesize_clips(synth, truth, o);
  Syntheses locked = with_locked_feet(made);
  return {score(synth, o, false, truth, std::move(made), norm), score(synth, o, true, truth, std::move(locked), norm)};
}

}  // namespace strider
