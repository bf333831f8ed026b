// Small motions the tests build themselves: a standing pose and a stylised
// walk along an arc (root speed m/s, turn rate rad/s), at 60 fps.
#pragma once
#include <cmath>

#include "motion/joints.h"

namespace strider::test {

inline std::array<Vec3, kJoints> standing_pose() {
  return {Vec3(0, 0.95, 0),       Vec3(0.09, 0.90, 0),     Vec3(0.09, 0.50, 0.02), Vec3(0.09, 0.08, 0),     Vec3(0.09, 0.02, 0.13),
          Vec3(-0.09, 0.90, 0),   Vec3(-0.09, 0.50, 0.02), Vec3(-0.09, 0.08, 0),   Vec3(-0.09, 0.02, 0.13), Vec3(0, 1.05, -0.01),
          Vec3(0, 1.25, 0),       Vec3(0, 1.50, 0),        Vec3(0, 1.60, 0.02),    Vec3(0.18, 1.42, 0),     Vec3(0.22, 1.15, 0),
          Vec3(0.24, 0.90, 0.03), Vec3(0.25, 0.80, 0.04),  Vec3(-0.18, 1.42, 0),   Vec3(-0.22, 1.15, 0),    Vec3(-0.24, 0.90, 0.03),
          Vec3(-0.25, 0.80, 0.04)};
}

// stride_follows_speed: legs reach in proportion to speed (at 1.2 m/s as
// before), so walks at different speeds differ in pose, not only in pace.
inline JointMotion walking_motion(int frames, double speed = 1.2, double turn = 0.0, double heading0 = 0.3, Vec3 start = Vec3(1.0, 0, -2.0),
                                  bool stride_follows_speed = false) {
  JointMotion m;
  m.name = "synthetic_walk";
  m.fps = 60;
  m.positions.resize(size_t(frames) * kJoints);
  auto pose = standing_pose();
  Vec3 root = start;
  double heading = heading0;
  for (int f = 0; f < frames; ++f) {
    double t = f / 60.0, phase = 2 * 3.14159265358979 * 0.9 * t;
    Quat q = yaw_rotation(heading);
    for (int j = 0; j < kJoints; ++j) {
      Vec3 p = pose[j];
      bool left_leg = j >= kLHip && j <= kLToe, right_leg = j >= kRHip && j <= kRToe;
      if (j == kLKnee || j == kLAnkle || j == kLToe || j == kRKnee || j == kRAnkle || j == kRToe) {
        double s = left_leg ? std::sin(phase) : std::sin(phase + 3.14159265358979);
        double reach = ((j == kLKnee || j == kRKnee) ? 0.12 : 0.25) * (stride_follows_speed ? speed / 1.2 : 1.0);
        p.z += reach * s;
        if (j != kLKnee && j != kRKnee) p.y += 0.08 * std::max(0.0, std::cos(phase + (left_leg ? 0 : 3.14159)));
      }
      if (!left_leg && !right_leg && j != kHips) p.x += 0.01 * std::sin(phase);  // sway
      m.at(f, j) = root + q * p;
    }
    heading += turn / 60.0;
    root += yaw_rotation(heading) * Vec3(0, 0, speed / 60.0);
  }
  return m;
}

}  // namespace strider::test
