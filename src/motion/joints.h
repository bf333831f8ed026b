// The 21-joint skeleton every model and metric uses (Holden 2016 order,
// DESIGN.md "Conventions"), and a motion of world joint positions on it.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "core/math.h"

namespace strider {

constexpr int kJoints = 21;
enum Joint : int {
  kHips,
  kLHip,
  kLKnee,
  kLAnkle,
  kLToe,
  kRHip,
  kRKnee,
  kRAnkle,
  kRToe,
  kLowerBack,
  kSpine,
  kNeck,
  kHead,
  kLShoulder,
  kLElbow,
  kLWrist,
  kLHandTip,
  kRShoulder,
  kRElbow,
  kRWrist,
  kRHandTip
};
extern const std::array<int, kJoints> kParents;
extern const std::array<const char*, kJoints> kJointNames;
// The foot joints whose contacts the features carry, in feature order:
// l_heel (ankle), l_toe, r_heel (ankle), r_toe.
constexpr std::array<int, 4> kFootJoints = {kLAnkle, kLToe, kRAnkle, kRToe};
// Index of the mirror-image joint (left <-> right).
extern const std::array<int, kJoints> kMirror;

// World joint positions over time: metres, Y up, ground at y = 0.
struct JointMotion {
  std::string name, source;
  double fps = 60;
  std::vector<Vec3> positions;  // frames × 21, frame-major

  int frames() const { return int(positions.size() / kJoints); }
  Vec3& at(int f, int j) { return positions[size_t(f) * kJoints + j]; }
  const Vec3& at(int f, int j) const { return positions[size_t(f) * kJoints + j]; }
};

// The motion at `fps`, positions interpolated linearly between frames (the
// last frame at or before the source's end).
JointMotion resample_joints(const JointMotion& motion, double fps);

// Index of a joint by its name in kJointNames; -1 if unknown.
int joint_index(const std::string& name);

}  // namespace strider
