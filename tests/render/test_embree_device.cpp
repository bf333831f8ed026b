// Embree errors surface where they happen: a failed call becomes
// an exception naming the call and Embree's reason, not a line on stderr
// and a black image.
#include <gtest/gtest.h>

#include <limits>
#include <utility>

#include "core/check.h"
#include "render/embree_device.h"
#include "render/embree_scene.h"

namespace strider {

TEST(EmbreeDevice, AFailedCallThrowsNamingTheCallAndTheReason) {
  RTCGeometry g = new_geometry(RTC_GEOMETRY_TYPE_TRIANGLE);
  rtcSetGeometryBuildQuality(g, RTCBuildQuality(99));
  try {
    check_embree("rtcSetGeometryBuildQuality");
    ADD_FAILURE() << "an invalid build quality passed the check";
  } catch (const InternalError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("rtcSetGeometryBuildQuality: "), std::string::npos) << msg;
    EXPECT_NE(msg.find("(invalid build quality)"), std::string::npos) << "Embree's own words: " << msg;
    EXPECT_NE(msg.find("src/render/embree_device.cpp:"), std::string::npos) << msg;
  }
  EXPECT_NO_THROW(check_embree("nothing")) << "the error was reported once";
  rtcReleaseGeometry(g);
}

namespace {
// The object id a ray from `origin` along -z hits first (0: the ground), and
// where (t); kNone and infinity when it hits nothing. Embree's own API.
constexpr uint32_t kNone = 0xffffffffu;
std::pair<uint32_t, float> first_hit(const EmbreeScene& scene, glm::vec3 origin) {
  RTCRayHit rh{};
  rh.ray.org_x = origin.x, rh.ray.org_y = origin.y, rh.ray.org_z = origin.z;
  rh.ray.dir_x = 0, rh.ray.dir_y = 0, rh.ray.dir_z = -1;
  rh.ray.tnear = 0, rh.ray.tfar = std::numeric_limits<float>::infinity();
  rh.ray.mask = 0xffffffffu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  rtcIntersect1(scene.handle(), &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return {kNone, std::numeric_limits<float>::infinity()};
  return {scene.object_id(rh.hit.geomID, rh.hit.primID), rh.ray.tfar};
}
}  // namespace

// A scene builds, and an update moves its geometry: a ray that missed the
// triangle hits it once a vertex moved over the ray, at the triangle's plane.
TEST(EmbreeDevice, ScenesBuildWithoutErrors) {
  SceneDesc desc;
  desc.spheres.push_back({{0, 1, 0}, 0.1f, {1, 0, 0}, 1});
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  mesh.triangles = {{0, 1, 2}};
  mesh.id = 7;
  desc.meshes.push_back(mesh);
  EmbreeScene scene(desc);
  EXPECT_NO_THROW(check_embree("the build"));
  const glm::vec3 probe(0.1f, 1.5f, 1.0f);  // outside x + y <= 1, inside x + y / 2 <= 1
  EXPECT_EQ(first_hit(scene, probe).first, kNone) << "the first triangle does not reach y = 1.5 at x = 0.1";
  EXPECT_EQ(first_hit(scene, {0.0f, 1.0f, 1.0f}).first, 1u) << "the sphere's centre line";
  EXPECT_EQ(first_hit(scene, {0.2f, 0.2f, 1.0f}).first, 7u) << "inside the triangle";
  mesh.positions[2] = {0, 2, 0};
  SceneDesc moved = desc;
  moved.meshes[0] = mesh;
  EXPECT_NO_THROW(scene.update(moved));
  EXPECT_NO_THROW(check_embree("after the update"));
  const auto [id, t] = first_hit(scene, probe);
  EXPECT_EQ(id, 7u) << "the moved triangle covers the probe";
  EXPECT_NEAR(t, 1.0f, 1e-5f) << "at the triangle's plane z = 0";
}

}  // namespace strider
