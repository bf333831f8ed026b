#include "shot/shot_scene.h"

#include <chrono>
#include <cmath>

#include "compose/strip.h"
#include "shot/body_scene.h"
#include "shot/skeleton_scene.h"

namespace strider {
namespace {

constexpr float kPi = 3.14159265f;
const Colour kRequested{0.92f, 0.92f, 0.95f};
const Colour kContact{0.85f, 0.10f, 0.08f};

glm::vec3 offset_point(const Vec3& p, const glm::vec3& o) { return glm::vec3(float(p.x), float(p.y), float(p.z)) + o; }

void add_contact_rings(SceneDesc& d, const SubjectMotion& s, int f, const glm::vec3& offset) {
  const auto& c = s.contacts[size_t(f)];
  for (int k = 0; k < 4; ++k) {
    if (!c[size_t(k)]) continue;
    glm::vec3 centre = offset_point(s.motion.at(f, kFootJoints[size_t(k)]), offset);
    Polyline ring;
    ring.radius = 0.007f;
    ring.colour = kContact;
    for (int i = 0; i <= 16; ++i) {
      float a = 2 * kPi * float(i) / 16;
      ring.points.emplace_back(centre.x + 0.07f * std::cos(a), 0.008f, centre.z + 0.07f * std::sin(a));
    }
    d.curves.push_back(std::move(ring));
  }
}

void add_subject(SceneDesc& d, const SubjectMotion& s, int f, const glm::vec3& offset, uint32_t id, Colour colour,
                 double* skin_seconds) {
  if (s.spec.show != ShowMode::Mesh) {
    JointMotion shifted;
    shifted.fps = s.motion.fps;
    shifted.positions.assign(s.motion.positions.begin() + ptrdiff_t(f) * kJoints,
                             s.motion.positions.begin() + ptrdiff_t(f + 1) * kJoints);
    for (Vec3& p : shifted.positions) p += Vec3(offset.x, offset.y, offset.z);
    SkeletonStyle style;
    style.body = s.spec.show == ShowMode::Both ? Colour(0.15f) : colour;
    if (s.spec.show == ShowMode::Both) style.joint_radius = 0.022f, style.bone_radius = 0.012f;
    size_t spheres = d.spheres.size(), capsules = d.capsules.size();
    add_skeleton(d, shifted, 0, s.contacts[size_t(f)], style);
    for (size_t i = spheres; i < d.spheres.size(); ++i) d.spheres[i].id = id;
    for (size_t i = capsules; i < d.capsules.size(); ++i) d.capsules[i].id = id;
  }
  if (s.has_mesh()) {
    auto t0 = std::chrono::steady_clock::now();
    PosedBody posed = posed_body(s, f);
    Mesh mesh = body_mesh(*s.body, posed, colour);
    if (skin_seconds) *skin_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (auto& p : mesh.positions) p += offset;
    mesh.id = id;
    d.meshes.push_back(std::move(mesh));
  }
}

}  // namespace

ShotGeometry shot_geometry(const ShotSpec& shot, const PreparedSubjects& prepared) {
  ShotGeometry g;
  for (auto& xz : integrate_path(shot.control)) g.requested.emplace_back(float(xz[0]), 0.003f, float(xz[1]));
  for (const SubjectMotion& s : prepared.subjects) g.achieved.push_back(ground_path(s.motion, 1));
  return g;
}

SceneDesc panel_scene(const PreparedSubjects& prepared, const ShotGeometry& g, const std::vector<int>& subjects,
                      const std::vector<glm::vec3>& offsets, int frame, double* skin_seconds) {
  SceneDesc d;
  for (size_t k = 0; k < subjects.size(); ++k) {
    const int i = subjects[k];
    const SubjectMotion& s = prepared.subjects[size_t(i)];
    const int f = subject_frame(s, frame);
    const glm::vec3 o = offsets[k];
    Polyline requested{{}, 0.010f, kRequested};
    for (size_t p = 0; p < g.requested.size(); p += 2) requested.points.push_back(g.requested[p] + o);
    d.fixed_curves.push_back(std::move(requested));
    Polyline achieved{{}, 0.013f, s.spec.colour * 0.8f};
    for (int p = 0; p <= f; p += 2) achieved.points.push_back(g.achieved[size_t(i)][size_t(p)] + o + glm::vec3(0, 0.002f, 0));
    d.curves.push_back(std::move(achieved));
    add_contact_rings(d, s, f, o);
    add_subject(d, s, f, o, uint32_t(i + 1), s.spec.colour, skin_seconds);
  }
  return d;
}

SceneDesc sequence_scene(const PreparedSubjects& prepared, const ShotGeometry& g, int subject, int first, int last,
                         int count, std::vector<int>* frames_used) {
  const SubjectMotion& s = prepared.subjects[size_t(subject)];
  SceneDesc d;
  Polyline requested{{}, 0.010f, kRequested};
  for (size_t p = size_t(first); p <= size_t(last) && p < g.requested.size(); p += 2) requested.points.push_back(g.requested[p]);
  d.curves.push_back(std::move(requested));
  Polyline achieved{{}, 0.013f, s.spec.colour * 0.8f};
  for (int p = first; p <= subject_frame(s, last); p += 2) achieved.points.push_back(g.achieved[size_t(subject)][size_t(p)]);
  d.curves.push_back(std::move(achieved));
  std::vector<int> frames = evenly_spaced(first, last, count);
  const Colour pale(0.93f, 0.93f, 0.92f);
  for (size_t k = 0; k < frames.size(); ++k) {
    // Fading with time: the first pose is mostly pale, the last one the subject's own colour.
    float w = frames.size() > 1 ? float(k) / float(frames.size() - 1) : 1.0f;
    add_subject(d, s, subject_frame(s, frames[k]), glm::vec3(0.0f), uint32_t(subject + 1),
                glm::mix(pale, s.spec.colour, 0.25f + 0.75f * w), nullptr);
  }
  if (frames_used) *frames_used = frames;
  return d;
}

}  // namespace strider
