// An AMASS file the tests write in AMASS's own layout: Z up, 120 fps,
// SMPL+H's 156 pose values, a body walking along AMASS's forward (+Y).
#pragma once
#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <vector>

#include "body/skinning.h"
#include "core/npz.h"

namespace strider::test {

// Pose of source frame f (120 fps): the hips swing, the body walks along +Y (AMASS's forward in Z up).
inline BodyPose yup_pose(double t) {
  BodyPose p;
  p.rotations[kLHipS] = Eigen::AngleAxisd(-0.5 * std::sin(6 * t), Eigen::Vector3d::UnitX()).toRotationMatrix();
  p.rotations[kRKneeS] = Eigen::AngleAxisd(0.6 + 0.3 * std::sin(6 * t), Eigen::Vector3d::UnitX()).toRotationMatrix();
  p.rotations[kLElbowS] = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY()).toRotationMatrix();
  p.rotations[kPelvis] = Eigen::AngleAxisd(0.3 * t, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return p;
}

inline void write_amass(const std::filesystem::path& path, int frames) {
  const Eigen::Matrix3d C = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();  // Z up → Y up
  std::vector<double> poses(size_t(frames) * 156, 0.0), trans(size_t(frames) * 3);
  for (int f = 0; f < frames; ++f) {
    BodyPose p = yup_pose(f / 120.0);
    p.rotations[kPelvis] = C.transpose() * p.rotations[kPelvis];  // back into AMASS's Z-up world
    for (int j = 0; j < 22; ++j) {
      Eigen::AngleAxisd aa(p.rotations[size_t(j)]);
      Eigen::Vector3d v = aa.axis() * aa.angle();
      for (int c = 0; c < 3; ++c) poses[size_t(f) * 156 + size_t(j) * 3 + size_t(c)] = v[c];
    }
    Eigen::Vector3d t(0.1, 1.2 * f / 120.0, 0.0);  // Z up: forward along y, height along z
    for (int c = 0; c < 3; ++c) trans[size_t(f) * 3 + size_t(c)] = t[c];
  }
  NpzArchive z;
  z["poses"] = npy_float64(poses, {size_t(frames), 156});
  z["trans"] = npy_float64(trans, {size_t(frames), 3});
  z["betas"] = npy_float64(std::vector<double>(16, 0.0), {16});
  z["mocap_framerate"] = npy_scalar(120);
  write_npz(path, z, true);
}

}  // namespace strider::test
