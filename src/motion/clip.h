// Skeletons and clips: the one in-memory form every reader (ASF/AMC, BVH)
// produces. A joint's world transform is its parent's transform times its
// local translation and rotation, exactly the BVH model:
//   pos_j = pos_p + G_p · t_j,   G_j = G_p · r_j.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "core/math.h"

namespace strider {

struct Skeleton {
  std::vector<std::string> names;
  std::vector<int> parents;     // -1 for the root; parents[j] < j
  std::vector<Vec3> offsets;    // rest translation from the parent joint, metres
  std::vector<Vec3> end_sites;  // tip of a leaf joint in its own frame (BVH "End Site"); 0 if none
  std::vector<bool> has_end_site;

  int size() const { return int(names.size()); }
  // Case-insensitive lookup; -1 when absent.
  int find(std::string_view name) const;
  std::vector<int> children(int joint) const;
  int add_joint(std::string name, int parent, Vec3 offset);
};

// The most joints a skeleton file may declare. Real rigs have tens to a few
// hundred; the readers' checks are linear per joint, so this bounds them
// (a file of a million joints would otherwise take hours).
constexpr int kMaxSkeletonJoints = 4096;

struct Clip {
  std::string name;    // e.g. "16_15"
  std::string source;  // path it was read from
  Skeleton skeleton;
  double fps = 60;
  // Per frame and joint (frame-major): local translation and rotation.
  std::vector<Vec3> translations;
  std::vector<Quat> rotations;

  int frames() const { return skeleton.size() ? int(rotations.size()) / skeleton.size() : 0; }
  Vec3& translation(int f, int j) { return translations[size_t(f) * skeleton.size() + j]; }
  Quat& rotation(int f, int j) { return rotations[size_t(f) * skeleton.size() + j]; }
  const Vec3& translation(int f, int j) const { return translations[size_t(f) * skeleton.size() + j]; }
  const Quat& rotation(int f, int j) const { return rotations[size_t(f) * skeleton.size() + j]; }
  // Appends one frame with rest translations and identity rotations; returns its index.
  int add_rest_frame();
};

// World positions (and optionally global rotations) of every joint at `frame`.
void forward_kinematics(const Clip& clip, int frame, std::vector<Vec3>& positions, std::vector<Quat>* globals = nullptr);

// Resamples to `fps` by linear interpolation of translations and slerp of
// rotations. An integer rate ratio (120 -> 60) picks every k-th frame exactly.
Clip resample(const Clip& clip, double fps);

}  // namespace strider
