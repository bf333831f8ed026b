#include "synth/metrics.h"

#include <cmath>

#include "core/math.h"
#include "motion/features.h"

namespace strider {

namespace {

constexpr double kFootHeight = 0.05, kSkateSpeed = 0.5;
// Skating is measured between frames 1/20 s apart: GMD and OmniControl score
// it on HumanML3D at 20 fps, and at 60 fps marker jitter alone triples the
// per-frame speed of a planted toe.
constexpr int kSkateStep = 3;

struct Smoothness {
  double msd = 0, accel = 0, skate_speed = 0;
  long frames = 0, accel_frames = 0, skate_pairs = 0, skating = 0, foot_frames = 0, feet_down = 0;
  GmdSkating gmd;
};

void add_smoothness(const std::vector<Vec3>& p, int length, Smoothness& s) {
  for (int t = 0; t + 1 < length; ++t)
    for (int j = 0; j < kJoints; ++j) {
      Vec3 d = p[size_t(t + 1) * kJoints + j] - p[size_t(t) * kJoints + j];
      s.msd += glm::dot(d, d) * kCm * kCm;
      ++s.frames;
    }
  for (int t = 1; t + 1 < length; ++t)
    for (int j = 0; j < kJoints; ++j) {
      Vec3 a = p[size_t(t + 1) * kJoints + j] - 2.0 * p[size_t(t) * kJoints + j] + p[size_t(t - 1) * kJoints + j];
      s.accel += glm::length(a) * kCm;
      ++s.accel_frames;
    }
  for (int j : kFootJoints)
    for (int t = 0; t < length; ++t) {
      s.feet_down += p[size_t(t) * kJoints + j].y < kFootHeight;
      ++s.foot_frames;
    }
  for (int j : kFootJoints)
    for (int t = 0; t + kSkateStep < length; ++t) {
      const Vec3& a = p[size_t(t) * kJoints + j];
      const Vec3& b = p[size_t(t + kSkateStep) * kJoints + j];
      if (a.y >= kFootHeight || b.y >= kFootHeight) continue;
      double speed = std::hypot(b.x - a.x, b.z - a.z) * kFeatureFps / kSkateStep;
      s.skate_speed += speed * kCm;
      s.skating += speed > kSkateSpeed;
      ++s.skate_pairs;
    }
  GmdSkating g = gmd_skating(p, length);
  s.gmd.skating += g.skating;
  s.gmd.pairs += g.pairs;
}

void finish_smoothness(const Smoothness& s, MotionMetrics& m) {
  m.msd_cm2 = s.frames ? s.msd / double(s.frames) : 0;
  m.accel_cm = s.accel_frames ? s.accel / double(s.accel_frames) : 0;
  m.skate_cm_s = s.skate_pairs ? s.skate_speed / double(s.skate_pairs) : 0;
  m.skate_ratio = s.skate_pairs ? double(s.skating) / double(s.skate_pairs) : 0;
  m.feet_down = s.foot_frames ? double(s.feet_down) / double(s.foot_frames) : 0;
  m.skate_ratio_gmd = s.gmd.pairs ? double(s.gmd.skating) / double(s.gmd.pairs) : 0;
}

}  // namespace

GmdSkating gmd_skating(const std::vector<Vec3>& p, int length) {
  // Every third frame of 60 fps is their 20 fps; speeds are per 1/20 s pair.
  const int n = length > 0 ? (length - 1) / kSkateStep + 1 : 0;
  GmdSkating out;
  if (n < 2) return out;
  const int pairs = n - 1;
  std::vector<char> skating(size_t(pairs), 0);
  for (int j : {kLToe, kRToe}) {
    std::vector<double> speed(static_cast<size_t>(pairs));
    for (int i = 0; i < pairs; ++i) {
      const Vec3& a = p[size_t(i * kSkateStep) * kJoints + j];
      const Vec3& b = p[size_t((i + 1) * kSkateStep) * kJoints + j];
      speed[size_t(i)] = std::hypot(b.x - a.x, b.z - a.z) * (kFeatureFps / kSkateStep);
    }
    for (int i = 0; i < pairs; ++i) {
      double sum = 0;
      for (int k = i - 2; k <= i + 2; ++k)
        if (k >= 0 && k < pairs) sum += speed[size_t(k)];
      const bool contact = p[size_t(i * kSkateStep) * kJoints + j].y < kFootHeight &&
                           p[size_t((i + 1) * kSkateStep) * kJoints + j].y < kFootHeight;
      if (contact && speed[size_t(i)] > kSkateSpeed && sum / 5 > kSkateSpeed) skating[size_t(i)] = 1;
    }
  }
  out.pairs = pairs;
  for (char c : skating) out.skating += c;
  return out;
}

std::vector<Vec3> window_world_joints(const MatrixF& window) {
  Features f;
  f.fps = kFeatureFps;
  f.values.resize(size_t(window.rows()) * kFeatures);
  for (Eigen::Index t = 0; t < window.rows(); ++t)
    for (int k = 0; k < kFeatures; ++k) f.values[size_t(t) * kFeatures + size_t(k)] = double(window(t, k));
  return integrate_features(f).positions;
}

MatrixF joint_errors_cm(const MatrixF& truth, const MatrixF& pred) {
  MatrixF e(truth.rows(), kJoints);
  for (Eigen::Index t = 0; t < truth.rows(); ++t)
    for (int j = 0; j < kJoints; ++j) e(t, j) = float((truth.block(t, 3 + 3 * j, 1, 3) - pred.block(t, 3 + 3 * j, 1, 3)).norm() * kCm);
  return e;
}

MotionMetrics smoothness_metrics(const std::vector<Vec3>& world, int frames) {
  MotionMetrics m;
  m.has_reference = false;
  Smoothness s;
  add_smoothness(world, frames, s);
  finish_smoothness(s, m);
  return m;
}

MotionMetrics reference_metrics(const WindowSet& truth) {
  MotionMetrics m;
  m.has_reference = false;
  Smoothness s;
  for (int w = 0; w < truth.count(); ++w) {
    const int length = truth.valid[size_t(w)];
    add_smoothness(window_world_joints(truth.data.middleRows(Eigen::Index(w) * truth.length, length)), length, s);
  }
  finish_smoothness(s, m);
  return m;
}

MotionMetrics motion_metrics(const WindowSet& truth, const MatrixF& pred, const Normalization& norm) {
  MotionMetrics m;
  Smoothness s;
  double mpjpe = 0, abs_n = 0, sq_n = 0, abs_m = 0, sq_m = 0, mac = 0;
  long joints = 0, values_n = 0, values_m = 0, mac_count = 0;
  for (int w = 0; w < truth.count(); ++w) {
    const int length = truth.valid[size_t(w)];
    const Eigen::Index first = Eigen::Index(w) * truth.length;
    MatrixF tw = truth.data.middleRows(first, length), pw = pred.middleRows(first, length);
    MatrixF e = joint_errors_cm(tw, pw);
    mpjpe += double(e.sum());
    joints += long(e.size());
    for (Eigen::Index t = 0; t < length; ++t)
      for (int k = 0; k < kFeatures; ++k) {
        double d = double(pw(t, k) - tw(t, k));
        double dn = d / double(norm.std[size_t(k)]);
        abs_n += std::abs(dn);
        sq_n += dn * dn;
        ++values_n;
        if (k >= 3 && k < 66) {
          abs_m += std::abs(d) * kCm;
          sq_m += d * d * kCm * kCm;
          ++values_m;
        }
      }
    std::vector<Vec3> tp = window_world_joints(tw), pp = window_world_joints(pw);
    add_smoothness(pp, length, s);
    for (int t = 1; t + 1 < length; ++t)
      for (int j = 0; j < kJoints; ++j) {
        auto acc = [&](const std::vector<Vec3>& p) {
          return p[size_t(t + 1) * kJoints + j] - 2.0 * p[size_t(t) * kJoints + j] + p[size_t(t - 1) * kJoints + j];
        };
        mac += glm::length(acc(pp) - acc(tp)) * kCm;
        ++mac_count;
      }
  }
  m.mpjpe_cm = joints ? mpjpe / double(joints) : 0;
  m.mae_norm = values_n ? abs_n / double(values_n) : 0;
  m.rmse_norm = values_n ? std::sqrt(sq_n / double(values_n)) : 0;
  m.mae_cm = values_m ? abs_m / double(values_m) : 0;
  m.rmse_cm = values_m ? std::sqrt(sq_m / double(values_m)) : 0;
  m.mac_cm = mac_count ? mac / double(mac_count) : 0;
  finish_smoothness(s, m);
  return m;
}

}  // namespace strider
