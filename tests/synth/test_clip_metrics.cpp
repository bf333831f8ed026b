// `strider metrics` (synth/clip_metrics.h): each metric on motion whose value
// is known in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "motion/synthetic.h"
#include "synth/clip_metrics.h"

namespace strider {
namespace {

// The standing pose moved by `at(f)` every frame (heels 8 cm, toes 2 cm up).
template <class Path>
Features moving_pose(int frames, Path at) {
  JointMotion m;
  m.fps = 60;
  m.positions.resize(size_t(frames) * kJoints);
  auto pose = test::standing_pose();
  for (int f = 0; f < frames; ++f)
    for (int j = 0; j < kJoints; ++j) m.at(f, j) = pose[size_t(j)] + at(f);
  return compute_features(m);
}

TEST(ClipMetrics, AMotionAgainstItselfHasNoError) {
  Features walk = compute_features(test::walking_motion(240, 1.2, 0.4));
  for (Alignment a : {Alignment::none, Alignment::root, Alignment::procrustes}) {
    ClipMetrics m = clip_metrics(walk, &walk, a);
    EXPECT_EQ(m.frames, 240);
    EXPECT_NEAR(m.motion.mpjpe_cm, 0, 1e-9);
    EXPECT_NEAR(m.world_mpjpe_cm, 0, 1e-6);
    EXPECT_NEAR(m.motion.mac_cm, 0, 1e-6);
    EXPECT_NEAR(m.control.forward_cm_s, 0, 1e-6);
  }
}

TEST(ClipMetrics, AlignmentRemovesAShiftAndATurnOnlyWhenAsked) {
  Features truth = compute_features(test::walking_motion(240, 1.2, 0.0, 0.3, Vec3(1.0, 0, -2.0)));
  Features shifted = compute_features(test::walking_motion(240, 1.2, 0.0, 0.3, Vec3(1.1, 0, -2.0)));
  EXPECT_NEAR(clip_metrics(shifted, &truth, Alignment::none).world_mpjpe_cm, 10, 1e-6);
  EXPECT_NEAR(clip_metrics(shifted, &truth, Alignment::root).world_mpjpe_cm, 0, 1e-6);
  EXPECT_NEAR(clip_metrics(shifted, &truth, Alignment::procrustes).world_mpjpe_cm, 0, 1e-6);
  EXPECT_NEAR(clip_metrics(shifted, &truth).motion.mpjpe_cm, 0, 1e-6);  // root-local: a shift is no error

  // The same walk heading a quarter turn away from another start.
  Features turned = compute_features(test::walking_motion(240, 1.2, 0.0, 0.3 + 1.5707963, Vec3(-3.0, 0, 4.0)));
  EXPECT_GT(clip_metrics(turned, &truth, Alignment::none).world_mpjpe_cm, 100);
  EXPECT_NEAR(clip_metrics(turned, &truth, Alignment::root).world_mpjpe_cm, 0, 1e-3);
  EXPECT_NEAR(clip_metrics(turned, &truth, Alignment::procrustes).world_mpjpe_cm, 0, 1e-3);
}

TEST(ClipMetrics, ARigidSlideSkatesAtItsSpeedWithoutAcceleration) {
  Features slide = moving_pose(120, [](int f) { return Vec3(0, 0, f / 60.0); });  // 1 m/s
  ClipMetrics m = clip_metrics(slide, nullptr);
  EXPECT_FALSE(m.has_truth);
  EXPECT_NEAR(m.motion.skate_cm_s, 100, 1e-6);  // only the toes (2 cm) count as down
  EXPECT_DOUBLE_EQ(m.motion.skate_ratio, 1.0);  // 1 m/s > 0.5 m/s
  EXPECT_DOUBLE_EQ(m.motion.feet_down, 0.5);
  EXPECT_NEAR(m.motion.accel_cm, 0, 1e-9);
  EXPECT_NEAR(m.jerk_cm, 0, 1e-9);
  EXPECT_NEAR(m.motion.msd_cm2, (100.0 / 60) * (100.0 / 60), 1e-6);  // (cm per frame)²
}

TEST(ClipMetrics, JerkOfACubicPathIsSixTimesItsCoefficient) {
  const double c = 1e-6;  // metres per frame³
  ClipMetrics m = clip_metrics(moving_pose(120, [&](int f) { return Vec3(0, 0, c * f * f * f); }), nullptr);
  EXPECT_NEAR(m.jerk_cm, 6 * c * 100, 1e-7);
}

TEST(ClipMetrics, PenetrationAndFloatMeasureTheFeetAgainstTheFloor) {
  ClipMetrics sunk = clip_metrics(moving_pose(60, [](int) { return Vec3(0, -0.10, 0); }), nullptr);
  EXPECT_NEAR(sunk.penetration_cm, (2 + 8 + 2 + 8) / 4.0, 1e-6);  // heels at −2 cm, toes at −8 cm
  EXPECT_NEAR(sunk.float_cm, 0, 1e-9);
  ClipMetrics lifted = clip_metrics(moving_pose(60, [](int) { return Vec3(0, 0.20, 0); }), nullptr);
  EXPECT_NEAR(lifted.penetration_cm, 0, 1e-9);
  EXPECT_NEAR(lifted.float_cm, 22 - 5, 1e-6);  // the toes, 22 cm up, 17 above the 5 cm of "down"
}

TEST(ClipMetrics, ScoresOnlyTheFramesBothHaveAndControlFollowingSeesSpeed) {
  Features truth = compute_features(test::walking_motion(240, 1.2, 0.0));
  Features slower = compute_features(test::walking_motion(180, 1.0, 0.0));
  ClipMetrics m = clip_metrics(slower, &truth);
  EXPECT_EQ(m.frames, 180);
  EXPECT_NEAR(m.control.forward_cm_s, 20, 0.5);  // 1.0 against 1.2 m/s
  EXPECT_NEAR(m.control.sideways_cm_s, 0, 0.5);
  Alignment a;
  EXPECT_TRUE(parse_alignment("procrustes", a));
  EXPECT_EQ(a, Alignment::procrustes);
  EXPECT_FALSE(parse_alignment("Procrustes!", a));
}

}  // namespace
}  // namespace strider
