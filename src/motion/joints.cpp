#include "motion/joints.h"

#include <algorithm>
#include <cmath>

namespace strider {

const std::array<int, kJoints> kParents = {-1, 0, 1, 2, 3, 0, 5, 6, 7, 0, 9, 10, 11, 11, 13, 14, 15, 11, 17, 18, 19};
const std::array<const char*, kJoints> kJointNames = {"hips",    "l_hip",   "l_knee",     "l_ankle",    "l_toe",   "r_hip",   "r_knee",
                                                      "r_ankle", "r_toe",   "lower_back", "spine",      "neck",    "head",    "l_shoulder",
                                                      "l_elbow", "l_wrist", "l_hand_tip", "r_shoulder", "r_elbow", "r_wrist", "r_hand_tip"};
const std::array<int, kJoints> kMirror = {0, 5, 6, 7, 8, 1, 2, 3, 4, 9, 10, 11, 12, 17, 18, 19, 20, 13, 14, 15, 16};

int joint_index(const std::string& name) {
  for (int j = 0; j < kJoints; ++j)
    if (name == kJointNames[j]) return j;
  return -1;
}

// Joint positions to `fps` by linear interpolation (arrays carry no rotations to slerp).
JointMotion resample_joints(const JointMotion& m, double fps) {
  if (std::abs(m.fps - fps) < 1e-9) return m;
  JointMotion out = m;
  out.fps = fps;
  const double duration = double(m.frames() - 1) / m.fps;
  const int frames = int(std::floor(duration * fps + 1e-9)) + 1;
  out.positions.resize(size_t(frames) * kJoints);
  for (int f = 0; f < frames; ++f) {
    const double s = std::min(double(f) / fps * m.fps, double(m.frames() - 1));
    const int i = int(s), k = std::min(i + 1, m.frames() - 1);
    const double u = s - i;
    for (int j = 0; j < kJoints; ++j) out.at(f, j) = (1 - u) * m.at(i, j) + u * m.at(k, j);
  }
  return out;
}

}  // namespace strider
