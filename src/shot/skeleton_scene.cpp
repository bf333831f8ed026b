#include "shot/skeleton_scene.h"

namespace strider {
namespace {
glm::vec3 to_f(const Vec3& v) { return glm::vec3(float(v.x), float(v.y), float(v.z)); }
}  // namespace

std::vector<glm::vec3> ground_path(const JointMotion& m, int step) {
  std::vector<glm::vec3> out;
  for (int f = 0; f < m.frames(); f += std::max(step, 1)) {
    const Vec3& h = m.at(f, kHips);
    out.emplace_back(float(h.x), 0.004f, float(h.z));
  }
  if (m.frames() > 1 && (m.frames() - 1) % std::max(step, 1) != 0) {
    const Vec3& h = m.at(m.frames() - 1, kHips);
    out.emplace_back(float(h.x), 0.004f, float(h.z));
  }
  return out;
}

void add_skeleton(SceneDesc& scene, const JointMotion& m, int f, const std::array<uint8_t, 4>& contacts,
                  const SkeletonStyle& style) {
  for (int j = 0; j < kJoints; ++j) {
    Colour c = style.body;
    for (int k = 0; k < 4; ++k)
      if (kFootJoints[k] == j && contacts[k]) c = style.contact;
    float r = j == kHead ? 2.6f * style.joint_radius : (j == kHips ? 1.4f : 1.0f) * style.joint_radius;
    scene.spheres.push_back({to_f(m.at(f, j)), r, c});
    if (kParents[j] >= 0)
      scene.capsules.push_back({to_f(m.at(f, kParents[j])), to_f(m.at(f, j)), style.bone_radius, style.body});
  }
}

SceneDesc skeleton_frame_scene(const JointMotion& m, int frame, const std::array<uint8_t, 4>& contacts,
                               const std::vector<glm::vec3>& path, const SkeletonStyle& style) {
  SceneDesc desc;
  if (!path.empty()) desc.curves.push_back({path, style.path_radius, style.path});
  add_skeleton(desc, m, frame, contacts, style);
  return desc;
}

}  // namespace strider
