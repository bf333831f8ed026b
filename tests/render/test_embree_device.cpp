// Embree errors surface where they happen (issue 14): a failed call becomes
// an exception naming the call and Embree's reason, not a line on stderr
// and a black image.
#include <gtest/gtest.h>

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

TEST(EmbreeDevice, ScenesBuildWithoutErrors) {
  SceneDesc desc;
  desc.spheres.push_back({{0, 1, 0}, 0.1f, {1, 0, 0}, 1});
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}};
  desc.meshes.push_back(mesh);
  EmbreeScene scene(desc);
  mesh.positions[2] = {0, 2, 0};
  SceneDesc moved = desc;
  moved.meshes[0] = mesh;
  EXPECT_NO_THROW(scene.update(moved));
  EXPECT_NO_THROW(check_embree("after the build"));
}

}  // namespace strider
