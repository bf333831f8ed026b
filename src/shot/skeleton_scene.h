// Turns one frame of a JointMotion into render geometry: joints as spheres,
// bones as capsules, feet coloured while in contact, and the root's path on
// the ground as a curve.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "motion/joints.h"
#include "render/scene.h"

namespace strider {

struct SkeletonStyle {
  Colour body{0.85f, 0.62f, 0.30f};     // joints and bones
  Colour contact{0.85f, 0.12f, 0.10f};  // a foot joint touching the ground
  Colour path{0.15f, 0.35f, 0.75f};     // root trajectory
  float joint_radius = 0.032f, bone_radius = 0.022f, path_radius = 0.012f;
};

// The root path (hips projected to just above the ground), every `step` frames.
std::vector<glm::vec3> ground_path(const JointMotion& motion, int step = 2);

// One frame's whole scene: the root path on the ground plus the skeleton.
SceneDesc skeleton_frame_scene(const JointMotion& motion, int frame, const std::array<uint8_t, 4>& contacts,
                               const std::vector<glm::vec3>& path, const SkeletonStyle& style = {});

void add_skeleton(SceneDesc& scene, const JointMotion& motion, int frame,
                  const std::array<uint8_t, 4>& contacts, const SkeletonStyle& style = {});

}  // namespace strider
