#include "motion/features.h"

#include <algorithm>
#include <cmath>

namespace strider {

std::vector<double> facing_headings(const JointMotion& m, double sigma60) {
  int n = m.frames();
  std::vector<Vec3> across(static_cast<size_t>(n));
  for (int f = 0; f < n; ++f)
    across[f] = (m.at(f, kLShoulder) - m.at(f, kRShoulder)) + (m.at(f, kLHip) - m.at(f, kRHip));
  double sigma = sigma60 * m.fps / 60.0;
  int radius = int(std::ceil(4 * sigma));
  std::vector<double> kernel(size_t(2 * radius + 1));
  for (int i = -radius; i <= radius; ++i) kernel[i + radius] = std::exp(-0.5 * i * i / (sigma * sigma));
  std::vector<double> heading(static_cast<size_t>(n));
  for (int f = 0; f < n; ++f) {
    Vec3 sum(0.0);
    for (int i = -radius; i <= radius; ++i) {
      int g = std::clamp(f + i, 0, n - 1);  // 'nearest' edges, as Holden's preprocessing
      sum += kernel[i + radius] * across[g];
    }
    Vec3 forward = glm::cross(sum, Vec3(0, 1, 0));
    heading[f] = std::atan2(forward.x, forward.z);
  }
  return heading;
}

Features compute_features(const JointMotion& m, const ContactParams& cp) {
  int n = m.frames();
  Features out;
  out.fps = m.fps;
  out.values.assign(size_t(n) * kFeatures, 0.0);
  if (n == 0) return out;
  std::vector<double> heading = facing_headings(m);
  std::vector<Vec3> root(static_cast<size_t>(n));
  for (int f = 0; f < n; ++f) root[f] = Vec3(m.at(f, kHips).x, 0, m.at(f, kHips).z);
  auto contacts = detect_contacts(m, cp);
  out.start_position = root[0];
  out.start_heading = heading[0];
  for (int f = 0; f < n; ++f) {
    double* r = out.row(f);
    Quat inv = glm::inverse(yaw_rotation(heading[f]));
    for (int j = 0; j < kJoints; ++j) {
      Vec3 local = inv * (m.at(f, j) - root[f]);
      r[3 + 3 * j] = local.x;
      r[4 + 3 * j] = local.y;
      r[5 + 3 * j] = local.z;
    }
    int g = f + 1 < n ? f : f - 1;  // the last frame repeats the previous velocity
    if (g >= 0) {
      Vec3 v = glm::inverse(yaw_rotation(heading[g + 1])) * (root[g + 1] - root[g]);
      r[kFeatVelX] = v.x;
      r[kFeatVelZ] = v.z;
      r[kFeatYaw] = wrap_angle(heading[g + 1] - heading[g]);
    }
    for (int k = 0; k < 4; ++k) r[kFeatContacts + k] = contacts[f][k];
  }
  return out;
}

std::vector<RootFrame> integrate_root(const Features& feat) {
  std::vector<RootFrame> out(size_t(feat.frames()));
  Vec3 translation = feat.start_position;
  double heading = feat.start_heading;
  for (int f = 0; f < feat.frames(); ++f) {
    const double* r = feat.row(f);
    out[size_t(f)] = {translation, heading};
    heading += r[kFeatYaw];
    translation += yaw_rotation(heading) * Vec3(r[kFeatVelX], 0, r[kFeatVelZ]);
  }
  return out;
}

JointMotion integrate_features(const Features& feat) {
  JointMotion m;
  m.fps = feat.fps;
  int n = feat.frames();
  m.positions.resize(size_t(n) * kJoints);
  std::vector<RootFrame> root = integrate_root(feat);
  for (int f = 0; f < n; ++f) {
    const double* r = feat.row(f);
    Quat rot = yaw_rotation(root[size_t(f)].heading);
    for (int j = 0; j < kJoints; ++j)
      m.at(f, j) = rot * Vec3(r[3 + 3 * j], r[4 + 3 * j], r[5 + 3 * j]) + root[size_t(f)].position;
  }
  return m;
}

void set_local_joints(Features& feat, const JointMotion& world) {
  std::vector<RootFrame> root = integrate_root(feat);
  for (int f = 0; f < feat.frames(); ++f) {
    Quat inv = glm::inverse(yaw_rotation(root[size_t(f)].heading));
    double* r = feat.row(f);
    for (int j = 0; j < kJoints; ++j) {
      Vec3 local = inv * (world.at(f, j) - root[size_t(f)].position);
      r[3 + 3 * j] = local.x;
      r[4 + 3 * j] = local.y;
      r[5 + 3 * j] = local.z;
    }
  }
}

}  // namespace strider
