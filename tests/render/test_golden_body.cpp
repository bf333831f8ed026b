// Golden image of one body frame: strider's generated body, skinned in a
// mid-stride pose, as a triangle mesh with smooth normals. Regenerate on
// purpose only: STRIDER_UPDATE_GOLDENS=1 tools/strider test -R Golden
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdlib>

#include "body/neutral_body.h"
#include "body/skinning.h"
#include "compose/compare.h"
#include "compose/picture.h"
#include "render/camera.h"
#include "render/embree_scene.h"
#include "render/renderer.h"
#include "shot/body_scene.h"

using namespace strider;

namespace {

Picture render_body_frame(double knee_deg) {
  static const BodyModel body = generate_neutral_body();
  BodyPose pose;
  auto rot = [](const Eigen::Vector3d& axis, double deg) {
    return Eigen::AngleAxisd(deg * 3.14159265358979 / 180, axis).toRotationMatrix();
  };
  pose.rotations[kLHipS] = rot(Eigen::Vector3d::UnitX(), -25);
  pose.rotations[kRHipS] = rot(Eigen::Vector3d::UnitX(), 15);
  pose.rotations[kRKneeS] = rot(Eigen::Vector3d::UnitX(), knee_deg);
  pose.rotations[kLShoulderS] = rot(Eigen::Vector3d::UnitZ(), -70);
  pose.rotations[kRShoulderS] = rot(Eigen::Vector3d::UnitZ(), 70);
  PosedBody posed;
  pose_body(body, shape_body(body, {0.5, 0.5}), pose, posed);
  SceneDesc desc;
  desc.meshes.push_back(body_mesh(body, posed, Colour(0.62f, 0.5f, 0.42f)));
  EmbreeScene scene(desc);
  RenderSettings s;
  s.width = 120;
  s.height = 160;
  s.spp = 4;
  Camera cam = frame_box(glm::vec3(-0.5f, 0, -0.4f), glm::vec3(0.5f, 1.8f, 0.4f), 120.0f / 160.0f);
  return to_picture(render_image(scene, cam, s, 7));
}

}  // namespace

TEST(Golden, BodyFrame) {
  std::filesystem::path golden = std::filesystem::path(STRIDER_TEST_DIR) / "golden" / "body_frame.png";
  Picture actual = render_body_frame(50);
  const char* update = std::getenv("STRIDER_UPDATE_GOLDENS");
  if (update && std::string(update) == "1") {
    write_picture(golden, actual);
    GTEST_SKIP() << "updated " << golden;
  }
  ASSERT_TRUE(std::filesystem::exists(golden)) << golden << " is missing; create it with STRIDER_UPDATE_GOLDENS=1";
  CompareResult r = compare_pictures(read_picture(golden), actual, 24, 0.002);
  ASSERT_TRUE(r.same_size);
  if (!r.passed) {
    write_picture("golden_body_frame_actual.png", actual);
    write_picture("golden_body_frame_diff.png", r.diff);
  }
  EXPECT_TRUE(r.passed) << "failing pixels " << r.failing_share * 100 << "% (max diff " << r.max_difference
                        << "); wrote golden_body_frame_{actual,diff}.png in the build folder";
}

TEST(Golden, BodyFrameDetectsABentKnee) {
  CompareResult r = compare_pictures(render_body_frame(50), render_body_frame(70));
  EXPECT_FALSE(r.passed) << "20 degrees more knee bend must fail the comparison";
}
