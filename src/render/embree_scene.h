// An Embree 3 scene built from a SceneDesc: the ground as two triangles,
// joints as sphere points, bones and trajectories as round linear curves
// (Embree's own primitives, no tessellation), bodies as triangle meshes. One device per process, with
// its ISA pinned so images are reproducible on one kind of machine.
#pragma once
#include <embree3/rtcore.h>

#include <string>
#include <vector>

#include "render/embree_device.h"
#include "render/scene.h"

namespace strider {

enum class Surface : unsigned { Ground, Sphere, Curve, FixedCurve, Mesh };  // capsules and polylines are curves

class EmbreeScene {
 public:
  explicit EmbreeScene(const SceneDesc& desc);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // The next frame: the same ground and fixed curves (the first scene's),
  // new spheres and curves (rebuilt: they are small), and meshes refitted in
  // place when their vertex and triangle counts match (a skinned body
  // moving), else rebuilt.
  void update(SceneDesc next);

  RTCScene handle() const { return scene_; }
  Surface surface(unsigned geom_id) const { return surfaces_[geom_id]; }
  // Albedo of a hit at world point p.
  Colour albedo(unsigned geom_id, unsigned prim_id, const glm::vec3& p) const;
  // Shading normal of a hit: interpolated vertex normals on meshes (Embree's
  // barycentrics u, v), the geometric normal `ng` elsewhere.
  glm::vec3 shading_normal(unsigned geom_id, unsigned prim_id, float u, float v, const glm::vec3& ng) const;
  // The object id (SceneDesc's `id`) of a hit; 0 for the ground.
  uint32_t object_id(unsigned geom_id, unsigned prim_id) const;
  const SceneDesc& desc() const { return desc_; }

 private:
  unsigned attach(RTCGeometry g, Surface s);
  void detach(unsigned& geom_id);
  void build_ground();
  void build_spheres();
  struct CurveTable {
    std::vector<Colour> colours;  // by primitive id
    std::vector<uint32_t> ids;
  };
  void build_curves(const std::vector<Capsule>& capsules, const std::vector<Polyline>& lines, Surface surface,
                    unsigned& geom, CurveTable& table);
  void build_meshes();
  bool same_topology(const SceneDesc& next) const;

  SceneDesc desc_;
  unsigned sphere_geom_ = RTC_INVALID_GEOMETRY_ID, curve_geom_ = RTC_INVALID_GEOMETRY_ID,
           fixed_curve_geom_ = RTC_INVALID_GEOMETRY_ID;
  CurveTable curves_, fixed_curves_;
  std::vector<unsigned> mesh_geoms_;    // by index into desc_.meshes
  RTCScene scene_ = nullptr;
  std::vector<Surface> surfaces_;       // by geometry id
  std::vector<int> mesh_of_;            // by geometry id: index into desc_.meshes, or -1
};

}  // namespace strider
