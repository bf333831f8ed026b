// Golden image of one skeleton frame, compared with idiff-style thresholds.
// Regenerate on purpose only: STRIDER_UPDATE_GOLDENS=1 tools/strider test -R Golden
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "compose/compare.h"
#include "compose/picture.h"
#include "core/parallel.h"
#include "motion/synthetic.h"
#include "render/renderer.h"
#include "shot/skeleton_scene.h"
#include "test_support.h"

using namespace strider;

namespace {

// The golden scene: one frame of the synthetic walk, optionally shifted sideways.
Picture render_golden_frame(double shift_x = 0) {
  JointMotion m = test::walking_motion(40, 1.2, 0.3);
  for (auto& p : m.positions) p.x += shift_x;
  EmbreeScene scene(skeleton_frame_scene(m, 20, {1, 1, 0, 0}, ground_path(m)));
  RenderSettings s;
  s.width = 160;
  s.height = 120;
  s.spp = 4;
  Camera cam = frame_box(glm::vec3(0.2f, 0, -2.5f), glm::vec3(2.0f, 1.7f, -0.8f), 160.0f / 120.0f);
  return to_picture(render_image(scene, cam, s, 20));
}

}  // namespace

TEST(Golden, SkeletonFrame) {
  std::filesystem::path golden = std::filesystem::path(STRIDER_TEST_DIR) / "golden" / "skeleton_frame.png";
  Picture actual = render_golden_frame();
  const char* update = std::getenv("STRIDER_UPDATE_GOLDENS");
  if (update && std::string(update) == "1") {
    write_picture(golden, actual);
    GTEST_SKIP() << "updated " << golden;
  }
  ASSERT_TRUE(std::filesystem::exists(golden)) << golden << " is missing; create it with STRIDER_UPDATE_GOLDENS=1";
  Picture expected = read_picture(golden);
  CompareResult r = compare_pictures(expected, actual, 24, 0.002);
  ASSERT_TRUE(r.same_size);
  if (!r.passed) {
    write_picture("golden_skeleton_frame_actual.png", actual);
    write_picture("golden_skeleton_frame_diff.png", r.diff);
  }
  EXPECT_TRUE(r.passed) << "failing pixels " << r.failing_share * 100 << "% (max diff " << r.max_difference
                        << "); wrote golden_skeleton_frame_{actual,diff}.png in the build folder";
}

TEST(Golden, DetectsAChangedImage) {
  // The comparison must fail on a real change: shift the skeleton 10 cm.
  CompareResult r = compare_pictures(render_golden_frame(), render_golden_frame(0.1));
  EXPECT_TRUE(r.same_size);
  EXPECT_FALSE(r.passed);
  EXPECT_GT(r.failing_share, 0.002);
}

TEST(Golden, DetectsAUniformShadingChange) {
  // Every channel 5 % brighter: no pixel moves past the 24/255 threshold,
  // so only the mean bound sees it.
  const Picture expected = render_golden_frame();
  Picture brighter = expected;
  for (uint8_t& v : brighter.rgb) v = uint8_t(std::min(255L, std::lround(v * 1.05)));
  const CompareResult r = compare_pictures(expected, brighter);
  EXPECT_EQ(r.failing_share, 0.0) << "max difference " << r.max_difference;
  EXPECT_GT(r.mean_difference, 1.0);
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(compare_pictures(expected, brighter, 24, 0.002, 2 * r.mean_difference).passed) << "a looser mean bound lets it through";
}

TEST(Render, SameBytesOnRerenderAndAnyThreadCount) {
  Picture first = render_golden_frame();
  Picture second = render_golden_frame();
  EXPECT_EQ(first.rgb, second.rgb);
  Picture one, two;
  set_thread_count(1);
  one = render_golden_frame();
  set_thread_count(2);
  two = render_golden_frame();
  set_thread_count(0);
  EXPECT_EQ(one.rgb, first.rgb);
  EXPECT_EQ(two.rgb, first.rgb);
}

// The ray counts against a count of our own: the recorded camera rays are
// intersected analytically with the sphere and the ground, and each hit
// casts one ambient-occlusion ray and at most one sun ray (none when the
// sun is behind the surface).
TEST(Render, CountsEveryRay) {
  SceneDesc desc;
  const glm::vec3 centre(0, 1, 0);
  const float radius = 0.5f;
  desc.spheres.push_back({centre, radius, Colour(0.8f)});
  EmbreeScene scene(desc);
  RenderSettings s;
  s.width = 32;
  s.height = 24;
  s.spp = 2;
  s.ao_rays = 1;
  RenderStats stats;
  std::vector<RayRecord> rays;
  render_image(scene, Camera{}, s, 0, &stats, &rays);
  EXPECT_EQ(stats.primary_rays, uint64_t(32 * 24 * 2));
  uint64_t camera = 0, shadow = 0, hits = 0;
  for (const RayRecord& r : rays) {
    if (r.shadow) {
      ++shadow;
      continue;
    }
    ++camera;
    const glm::vec3 d = glm::normalize(r.direction), oc = r.origin - centre;
    const float b = glm::dot(oc, d), c = glm::dot(oc, oc) - radius * radius;
    const bool sphere = b * b - c >= 0 && -b + std::sqrt(std::max(0.0f, b * b - c)) > 0;
    bool ground = false;
    if (d.y < 0) {
      const glm::vec3 p = r.origin + d * (-r.origin.y / d.y);
      ground = std::abs(p.x) <= desc.ground.half_size && std::abs(p.z) <= desc.ground.half_size;
    }
    hits += sphere || ground;
  }
  EXPECT_EQ(camera, stats.primary_rays);
  EXPECT_EQ(shadow, stats.shadow_rays);
  EXPECT_GT(hits, 0u);
  EXPECT_LT(hits, camera) << "the camera sees sky too";
  EXPECT_GE(stats.shadow_rays, hits) << "one ambient-occlusion ray per hit";
  EXPECT_LE(stats.shadow_rays, 2 * hits) << "and at most one sun ray";
}
