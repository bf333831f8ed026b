#include "render/embree_scene.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace strider {

unsigned EmbreeScene::attach(RTCGeometry g, Surface s) {
  if (s != Surface::Mesh) rtcSetGeometryBuildQuality(g, RTC_BUILD_QUALITY_MEDIUM);
  rtcCommitGeometry(g);
  check_embree("rtcCommitGeometry");
  unsigned id = rtcAttachGeometry(scene_, g);
  rtcReleaseGeometry(g);
  check_embree("rtcAttachGeometry");
  if (surfaces_.size() <= id) surfaces_.resize(id + 1);
  if (mesh_of_.size() <= id) mesh_of_.resize(id + 1, -1);
  surfaces_[id] = s;
  mesh_of_[id] = -1;
  return id;
}

void EmbreeScene::detach(unsigned& id) {
  if (id == RTC_INVALID_GEOMETRY_ID) return;
  rtcDetachGeometry(scene_, id);
  id = RTC_INVALID_GEOMETRY_ID;
}

void EmbreeScene::build_ground() {
  RTCGeometry g = new_geometry(RTC_GEOMETRY_TYPE_TRIANGLE);
  float h = desc_.ground.half_size;
  auto* v = static_cast<float*>(new_geometry_buffer(g, RTC_BUFFER_TYPE_VERTEX, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 4));
  float verts[12] = {-h, 0, -h, h, 0, -h, h, 0, h, -h, 0, h};
  std::copy(verts, verts + 12, v);
  auto* idx = static_cast<unsigned*>(new_geometry_buffer(g, RTC_BUFFER_TYPE_INDEX, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), 2));
  unsigned tris[6] = {0, 2, 1, 0, 3, 2};
  std::copy(tris, tris + 6, idx);
  attach(g, Surface::Ground);
}

void EmbreeScene::build_spheres() {
  detach(sphere_geom_);
  if (desc_.spheres.empty()) return;
  RTCGeometry g = new_geometry(RTC_GEOMETRY_TYPE_SPHERE_POINT);
  auto* v = static_cast<float*>(new_geometry_buffer(g, RTC_BUFFER_TYPE_VERTEX, RTC_FORMAT_FLOAT4, 4 * sizeof(float), desc_.spheres.size()));
  for (size_t i = 0; i < desc_.spheres.size(); ++i) {
    const Sphere& s = desc_.spheres[i];
    v[4 * i + 0] = s.centre.x;
    v[4 * i + 1] = s.centre.y;
    v[4 * i + 2] = s.centre.z;
    v[4 * i + 3] = s.radius;
  }
  sphere_geom_ = attach(g, Surface::Sphere);
}

// Capsules and polylines share one curve geometry: a segment starts at vertex index[i].
void EmbreeScene::build_curves(const std::vector<Capsule>& capsules, const std::vector<Polyline>& lines, Surface surface,
                               unsigned& geom, CurveTable& table) {
  detach(geom);
  table.colours.clear();
  table.ids.clear();
  std::vector<float> verts;
  std::vector<unsigned> segments;
  auto add_vertex = [&](const glm::vec3& p, float r) {
    verts.insert(verts.end(), {p.x, p.y, p.z, r});
    return unsigned(verts.size() / 4 - 1);
  };
  for (const Capsule& c : capsules) {
    unsigned a = add_vertex(c.a, c.radius);
    add_vertex(c.b, c.radius);
    segments.push_back(a);
    table.colours.push_back(c.colour);
    table.ids.push_back(c.id);
  }
  for (const Polyline& line : lines) {
    if (line.points.size() < 2) continue;
    unsigned first = add_vertex(line.points[0], line.radius);
    for (size_t i = 1; i < line.points.size(); ++i) {
      add_vertex(line.points[i], line.radius);
      segments.push_back(first + unsigned(i - 1));
      table.colours.push_back(line.colour);
      table.ids.push_back(line.id);
    }
  }
  if (segments.empty()) return;
  RTCGeometry g = new_geometry(RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE);
  auto* v = static_cast<float*>(new_geometry_buffer(g, RTC_BUFFER_TYPE_VERTEX, RTC_FORMAT_FLOAT4, 4 * sizeof(float), verts.size() / 4));
  std::copy(verts.begin(), verts.end(), v);
  auto* idx = static_cast<unsigned*>(new_geometry_buffer(g, RTC_BUFFER_TYPE_INDEX, RTC_FORMAT_UINT, sizeof(unsigned), segments.size()));
  std::copy(segments.begin(), segments.end(), idx);
  geom = attach(g, surface);
}

void EmbreeScene::build_meshes() {
  for (unsigned& id : mesh_geoms_) detach(id);
  mesh_geoms_.clear();
  for (size_t m = 0; m < desc_.meshes.size(); ++m) {
    const Mesh& mesh = desc_.meshes[m];
    if (mesh.triangles.empty()) {
      mesh_geoms_.push_back(RTC_INVALID_GEOMETRY_ID);
      continue;
    }
    RTCGeometry g = new_geometry(RTC_GEOMETRY_TYPE_TRIANGLE);
    // Refit, not rebuild, when update() moves the vertices of the same mesh.
    rtcSetGeometryBuildQuality(g, RTC_BUILD_QUALITY_REFIT);
    auto* v = static_cast<float*>(new_geometry_buffer(g, RTC_BUFFER_TYPE_VERTEX, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                          mesh.positions.size()));
    for (size_t i = 0; i < mesh.positions.size(); ++i)
      for (int c = 0; c < 3; ++c) v[3 * i + size_t(c)] = mesh.positions[i][c];
    auto* idx = static_cast<unsigned*>(new_geometry_buffer(g, RTC_BUFFER_TYPE_INDEX, RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                                               mesh.triangles.size()));
    for (size_t i = 0; i < mesh.triangles.size(); ++i)
      for (int c = 0; c < 3; ++c) idx[3 * i + size_t(c)] = mesh.triangles[i][c];
    unsigned id = attach(g, Surface::Mesh);
    mesh_of_[id] = int(m);
    mesh_geoms_.push_back(id);
  }
}

EmbreeScene::EmbreeScene(const SceneDesc& desc) : desc_(desc) {
  scene_ = rtcNewScene(embree_device());
  check_embree("rtcNewScene");
  STRIDER_CHECK(scene_ != nullptr, "rtcNewScene gave no scene");
  // LOW builds a two-level structure (one BVH per geometry), the only mode
  // where Embree honours per-geometry quality; with the DYNAMIC flag a body
  // that moves is refitted (0.16 ms for 20k triangles, against 2.3 ms for a
  // rebuild), and the rest keeps MEDIUM quality BVHs.
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_DYNAMIC);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_LOW);
  build_ground();
  build_spheres();
  build_curves(desc_.capsules, desc_.curves, Surface::Curve, curve_geom_, curves_);
  build_curves({}, desc_.fixed_curves, Surface::FixedCurve, fixed_curve_geom_, fixed_curves_);
  build_meshes();
  rtcCommitScene(scene_);
  check_embree("rtcCommitScene");
}

bool EmbreeScene::same_topology(const SceneDesc& next) const {
  if (next.meshes.size() != desc_.meshes.size()) return false;
  for (size_t m = 0; m < next.meshes.size(); ++m)
    if (next.meshes[m].positions.size() != desc_.meshes[m].positions.size() ||
        next.meshes[m].triangles.size() != desc_.meshes[m].triangles.size())
      return false;
  return true;
}

void EmbreeScene::update(SceneDesc next) {
  const bool refit = same_topology(next);
  desc_.spheres = std::move(next.spheres);
  desc_.capsules = std::move(next.capsules);
  desc_.curves = std::move(next.curves);
  desc_.ground = next.ground;
  build_spheres();
  build_curves(desc_.capsules, desc_.curves, Surface::Curve, curve_geom_, curves_);
  if (refit) {
    // Same meshes, new poses: overwrite the vertices and let Embree refit the BVH.
    for (size_t m = 0; m < next.meshes.size(); ++m) {
      desc_.meshes[m] = std::move(next.meshes[m]);
      if (mesh_geoms_[m] == RTC_INVALID_GEOMETRY_ID) continue;
      RTCGeometry g = rtcGetGeometry(scene_, mesh_geoms_[m]);
      auto* v = static_cast<float*>(rtcGetGeometryBufferData(g, RTC_BUFFER_TYPE_VERTEX, 0));
      check_embree("rtcGetGeometryBufferData");
      const Mesh& mesh = desc_.meshes[m];
      for (size_t i = 0; i < mesh.positions.size(); ++i)
        for (int c = 0; c < 3; ++c) v[3 * i + size_t(c)] = mesh.positions[i][c];
      rtcUpdateGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0);
      rtcCommitGeometry(g);
      check_embree("rtcCommitGeometry (refit)");
    }
  } else {
    desc_.meshes = std::move(next.meshes);
    build_meshes();
  }
  rtcCommitScene(scene_);
  check_embree("rtcCommitScene (update)");
}

EmbreeScene::~EmbreeScene() {
  if (scene_) rtcReleaseScene(scene_);
}

Colour EmbreeScene::albedo(unsigned geom_id, unsigned prim_id, const glm::vec3& p) const {
  switch (surfaces_[geom_id]) {
    case Surface::Ground: {
      float s = desc_.ground.checker;
      int parity = (int(std::floor(p.x / s)) + int(std::floor(p.z / s))) & 1;
      return parity ? desc_.ground.a : desc_.ground.b;
    }
    case Surface::Sphere: return desc_.spheres[prim_id].colour;
    case Surface::Curve: return curves_.colours[prim_id];
    case Surface::FixedCurve: return fixed_curves_.colours[prim_id];
    case Surface::Mesh: return desc_.meshes[size_t(mesh_of_[geom_id])].colour;
  }
  return Colour(1.0f);
}

uint32_t EmbreeScene::object_id(unsigned geom_id, unsigned prim_id) const {
  switch (surfaces_[geom_id]) {
    case Surface::Ground: return 0;
    case Surface::Sphere: return desc_.spheres[prim_id].id;
    case Surface::Curve: return curves_.ids[prim_id];
    case Surface::FixedCurve: return fixed_curves_.ids[prim_id];
    case Surface::Mesh: return desc_.meshes[size_t(mesh_of_[geom_id])].id;
  }
  return 0;
}

glm::vec3 EmbreeScene::shading_normal(unsigned geom_id, unsigned prim_id, float u, float v, const glm::vec3& ng) const {
  if (surfaces_[geom_id] != Surface::Mesh) return ng;
  const Mesh& m = desc_.meshes[size_t(mesh_of_[geom_id])];
  if (m.normals.size() != m.positions.size()) return ng;
  const glm::uvec3& t = m.triangles[prim_id];
  glm::vec3 n = (1 - u - v) * m.normals[t.x] + u * m.normals[t.y] + v * m.normals[t.z];
  float len = glm::length(n);
  return len > 0 ? n / len : ng;
}

}  // namespace strider
