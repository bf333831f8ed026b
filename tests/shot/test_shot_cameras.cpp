// A shot's panel cameras against their definitions (shot_cameras.h, issue 16):
// fixed frames every pose of the rendered range; orbit looks at the follow
// camera's target from the same distance and height, at an azimuth that
// turns at the shot's orbit speed.
#include <gtest/gtest.h>

#include <cmath>

#include "motion/synthetic.h"
#include "shot/shot_cameras.h"

using namespace strider;

namespace {

PreparedSubjects one_walker(int frames) {
  PreparedSubjects p;
  SubjectMotion s;
  s.motion = test::walking_motion(frames, 1.4, 0.5);
  p.subjects.push_back(std::move(s));
  p.frames = frames;
  return p;
}

// Whether world point p lies in the camera's view (pinhole, vertical fov,
// aspect on x), with `margin` of the half-extent to spare.
bool in_view(const Camera& c, const glm::vec3& p, float aspect, float margin = 0) {
  const glm::vec3 f = glm::normalize(c.target - c.eye), r = glm::normalize(glm::cross(f, c.up)), u = glm::cross(r, f);
  const glm::vec3 d = p - c.eye;
  const float z = glm::dot(d, f), t = std::tan(glm::radians(c.vfov_deg) / 2);
  if (z <= 0) return false;
  return std::abs(glm::dot(d, r) / z) <= t * aspect * (1 - margin) && std::abs(glm::dot(d, u) / z) <= t * (1 - margin);
}

}  // namespace

TEST(ShotCameras, FixedFramesEveryPoseOfTheRenderedRange) {
  PreparedSubjects p = one_walker(300);
  const float aspect = 16.0f / 9;
  std::vector<Camera> cams = panel_cameras(p, {0}, {glm::vec3(0)}, PanelCamera::Fixed, 60, 240, aspect, 0);
  ASSERT_EQ(cams.size(), 300u);
  for (const Camera& c : cams) EXPECT_EQ(c.eye, cams[0].eye) << "one camera for the whole shot";
  const JointMotion& m = p.subjects[0].motion;
  int outside = 0;
  for (int f = 60; f <= 240; ++f)
    for (int j = 0; j < kJoints; ++j) outside += !in_view(cams[0], glm::vec3(m.at(f, j)), aspect);
  EXPECT_EQ(outside, 0) << "joints of frames 60..240 out of view";
}

TEST(ShotCameras, OrbitCirclesTheFollowTargetAtItsSpeed) {
  PreparedSubjects p = one_walker(300);
  const float aspect = 16.0f / 9;
  const double speed = 20;  // degrees per second
  std::vector<Camera> follow = panel_cameras(p, {0}, {glm::vec3(0)}, PanelCamera::Follow, 0, 299, aspect, speed);
  std::vector<Camera> orbit = panel_cameras(p, {0}, {glm::vec3(0)}, PanelCamera::Orbit, 30, 299, aspect, speed);
  ASSERT_EQ(orbit.size(), follow.size());
  const JointMotion& m = p.subjects[0].motion;
  for (int f = 0; f < 300; ++f) {
    const Camera& c = orbit[size_t(f)];
    EXPECT_EQ(c.target, follow[size_t(f)].target) << "frame " << f;
    const glm::vec3 d = c.eye - c.target;
    EXPECT_NEAR(std::hypot(d.x, d.z), 3.4, 1e-4) << "frame " << f;
    EXPECT_NEAR(d.y, 0.8, 1e-5);
    // Azimuth 30° at the first rendered frame (30), turning at `speed`.
    const double want = 30 + speed * (f - 30) / 60.0, got = std::atan2(d.x, d.z) * 180 / 3.14159265358979;
    EXPECT_NEAR(std::remainder(got - want, 360.0), 0, 1e-3) << "frame " << f;
    // The walker's hips stay in view all the way round.
    EXPECT_TRUE(in_view(c, glm::vec3(m.at(f, kHips)), aspect, 0.2f)) << "frame " << f;
  }
}
