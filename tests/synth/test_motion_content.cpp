#include <gtest/gtest.h>

#include "motion/features.h"
#include "motion/synthetic.h"
#include "synth/motion_content.h"

using namespace strider;

namespace {

DatasetClip clip_of(const JointMotion& m, const std::string& content = "") {
  DatasetClip c;
  c.name = "clip";
  c.features = compute_features(m);
  c.content = content;
  return c;
}

// Walking in place, the whole body carried sideways (along its own x) at `speed`.
JointMotion sidestepping(int frames, double speed) {
  const double heading = 0.3;
  JointMotion m = test::walking_motion(frames, 0.0, 0.0, heading);
  const Vec3 side = yaw_rotation(heading) * Vec3(1, 0, 0);
  for (int f = 0; f < frames; ++f)
    for (int j = 0; j < kJoints; ++j) m.at(f, j) += side * (speed * f / 60.0);
  return m;
}

}  // namespace

TEST(MotionContent, NamedContentsMapToTheirGroups) {
  EXPECT_EQ(content_group_of_name("walk"), "walk");
  EXPECT_EQ(content_group_of_name("walk-turn-right"), "turn");
  EXPECT_EQ(content_group_of_name("walk-left"), "sidestep");
  EXPECT_EQ(content_group_of_name("walk-back"), "backward");
  EXPECT_EQ(content_group_of_name("dash"), "run");
  EXPECT_EQ(content_group_of_name("kata"), "");
  EXPECT_EQ(content_groups().front(), "walk");
  EXPECT_EQ(content_groups().back(), "other");
}

// Without a name, the clip's own control decides, with the thresholds of
// synth/motion_content.h.
TEST(MotionContent, UnnamedClipsAreGroupedByTheirControl) {
  EXPECT_EQ(content_group(clip_of(test::walking_motion(240, 1.2))), "walk");
  EXPECT_EQ(content_group(clip_of(test::walking_motion(240, 3.0))), "run");
  EXPECT_EQ(content_group(clip_of(test::walking_motion(240, -1.0))), "backward");
  EXPECT_EQ(content_group(clip_of(test::walking_motion(240, 1.2, 1.2))), "turn") << "1.2 rad/s is 69 deg/s";
  EXPECT_EQ(content_group(clip_of(test::walking_motion(240, 1.2, 0.3))), "walk") << "17 deg/s is a curving walk";
  EXPECT_EQ(content_group(clip_of(sidestepping(240, 0.8))), "sidestep");
  EXPECT_EQ(content_group(clip_of(sidestepping(240, -0.8))), "sidestep");
  EXPECT_EQ(content_group(clip_of(test::walking_motion(240, 0.0))), "other") << "walking in place goes nowhere";
}

TEST(MotionContent, ANamedContentOverridesTheControl) {
  EXPECT_EQ(content_group(clip_of(test::walking_motion(240, 1.2), "walk-left")), "sidestep");
  EXPECT_EQ(content_group(clip_of(test::walking_motion(240, 1.2), "kata")), "walk") << "an unknown name falls back to the control";
}
