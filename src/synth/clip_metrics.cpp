#include "synth/clip_metrics.h"

#include <algorithm>
#include <cmath>

#include "core/math.h"

namespace strider {

namespace {

constexpr double kFootDown = 0.05;

Features first_frames(const Features& f, int frames) {
  Features out = f;
  out.values.resize(size_t(frames) * kFeatures);
  return out;
}

MatrixF as_matrix(const Features& f) {
  MatrixF m(f.frames(), kFeatures);
  for (int t = 0; t < f.frames(); ++t)
    for (int k = 0; k < kFeatures; ++k) m(t, k) = float(f.row(t)[k]);
  return m;
}

// p' = R_y(angle) (p − pivot) + pivot + shift, on the ground plane.
Vec3 yaw_about(const Vec3& p, double angle, const Vec3& pivot, const Vec3& shift) {
  const double c = std::cos(angle), s = std::sin(angle), x = p.x - pivot.x, z = p.z - pivot.z;
  return {c * x + s * z + pivot.x + shift.x, p.y, -s * x + c * z + pivot.z + shift.z};
}

double mean_jerk_cm(const std::vector<Vec3>& p, int frames) {
  double sum = 0;
  long n = 0;
  for (int t = 1; t + 2 < frames; ++t)
    for (int j = 0; j < kJoints; ++j) {
      auto at = [&](int f) { return p[size_t(f) * kJoints + j]; };
      sum += glm::length(at(t + 2) - 3.0 * at(t + 1) + 3.0 * at(t) - at(t - 1)) * kCm;
      ++n;
    }
  return n ? sum / double(n) : 0;
}

void ground_contact(const std::vector<Vec3>& p, int frames, ClipMetrics& m) {
  double below = 0, above = 0;
  for (int t = 0; t < frames; ++t) {
    double lowest = 1e30;
    for (int j : kFootJoints) {
      const double y = p[size_t(t) * kJoints + j].y;
      below += std::max(0.0, -y);
      lowest = std::min(lowest, y);
    }
    above += std::max(0.0, lowest - kFootDown);
  }
  m.penetration_cm = frames ? below * kCm / (4.0 * frames) : 0;
  m.float_cm = frames ? above * kCm / frames : 0;
}

}  // namespace

bool parse_alignment(const std::string& text, Alignment& out) {
  if (text == "none")
    out = Alignment::none;
  else if (text == "root")
    out = Alignment::root;
  else if (text == "procrustes")
    out = Alignment::procrustes;
  else
    return false;
  return true;
}

std::vector<Vec3> aligned_world_joints(const Features& motion, const Features& truth, Alignment align) {
  std::vector<Vec3> out = integrate_features(motion).positions;
  if (align == Alignment::none || out.empty()) return out;
  if (align == Alignment::root) {
    // yaw_about turns a heading h (atan2(x, z)) into h + angle.
    const double angle = truth.start_heading - motion.start_heading;
    for (Vec3& p : out) p = yaw_about(p, angle, motion.start_position, truth.start_position - motion.start_position);
    return out;
  }
  const std::vector<Vec3> target = integrate_features(truth).positions;
  if (target.size() != out.size()) return out;
  // Procrustes on the ground plane: centre both, then the angle that
  // maximizes Σ g · R m is atan2(Σ gx mz − gz mx, Σ gx mx + gz mz).
  Vec3 cm(0.0), cg(0.0);
  for (size_t i = 0; i < out.size(); ++i) cm += out[i], cg += target[i];
  cm /= double(out.size());
  cg /= double(out.size());
  double a = 0, b = 0;
  for (size_t i = 0; i < out.size(); ++i) {
    const double mx = out[i].x - cm.x, mz = out[i].z - cm.z, gx = target[i].x - cg.x, gz = target[i].z - cg.z;
    a += gx * mx + gz * mz;
    b += gx * mz - gz * mx;
  }
  const double angle = std::atan2(b, a);
  for (Vec3& p : out) p = yaw_about(p, angle, Vec3(cm.x, 0, cm.z), Vec3(cg.x - cm.x, 0, cg.z - cm.z));
  return out;
}

ClipMetrics clip_metrics(const Features& motion_in, const Features* truth_in, Alignment align) {
  ClipMetrics m;
  m.has_truth = truth_in != nullptr;
  m.frames = truth_in ? std::min(motion_in.frames(), truth_in->frames()) : motion_in.frames();
  const Features motion = first_frames(motion_in, m.frames);
  const std::vector<Vec3> world = integrate_features(motion).positions;
  m.motion = smoothness_metrics(world, m.frames);
  m.jerk_cm = mean_jerk_cm(world, m.frames);
  ground_contact(world, m.frames, m);
  if (!truth_in || m.frames == 0) return m;

  const Features truth = first_frames(*truth_in, m.frames);
  const std::vector<Vec3> truth_world = integrate_features(truth).positions;
  m.motion.has_reference = true;
  const MatrixF mf = as_matrix(motion), tf = as_matrix(truth);
  MatrixF e = joint_errors_cm(tf, mf);
  m.motion.mpjpe_cm = double(e.mean());
  double abs = 0, sq = 0;
  for (int t = 0; t < m.frames; ++t)
    for (int k = 3; k < 66; ++k) {
      const double d = (motion.row(t)[k] - truth.row(t)[k]) * kCm;
      abs += std::abs(d);
      sq += d * d;
    }
  const double values = double(m.frames) * 63;
  m.motion.mae_cm = abs / values;
  m.motion.rmse_cm = std::sqrt(sq / values);

  const std::vector<Vec3> aligned = aligned_world_joints(motion, truth, align);
  double err = 0;
  for (size_t i = 0; i < aligned.size(); ++i) err += glm::length(aligned[i] - truth_world[i]) * kCm;
  m.world_mpjpe_cm = err / double(aligned.size());

  const std::vector<Vec3> started = aligned_world_joints(motion, truth, Alignment::root);
  double mac = 0;
  long n = 0;
  for (int t = 1; t + 1 < m.frames; ++t)
    for (int j = 0; j < kJoints; ++j) {
      auto acc = [&](const std::vector<Vec3>& p) {
        return p[size_t(t + 1) * kJoints + j] - 2.0 * p[size_t(t) * kJoints + j] + p[size_t(t - 1) * kJoints + j];
      };
      mac += glm::length(acc(started) - acc(truth_world)) * kCm;
      ++n;
    }
  m.motion.mac_cm = n ? mac / double(n) : 0;
  m.control = control_following(motion, tf.middleCols(kFeatVelX, 3));
  return m;
}

}  // namespace strider
