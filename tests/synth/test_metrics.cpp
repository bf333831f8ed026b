#include <gtest/gtest.h>

#include "motion/features.h"
#include "motion/synthetic.h"
#include "synth/metrics.h"

using namespace strider;

namespace {
WindowSet window_of(const JointMotion& m) {
  Features f = compute_features(m);
  WindowSet w;
  w.length = f.frames();
  w.data.resize(f.frames(), kFeatures);
  for (int t = 0; t < f.frames(); ++t)
    for (int k = 0; k < kFeatures; ++k) w.data(t, k) = float(f.row(t)[k]);
  w.clip = {0};
  w.start = {0};
  w.valid = {f.frames()};
  return w;
}
Normalization unit_norm() {
  Normalization n;
  n.mean.assign(kFeatures, 0.f);
  n.std.assign(kFeatures, 1.f);
  return n;
}
}  // namespace

TEST(Metrics, IdenticalMotionHasZeroErrorAndTheTruthsSmoothness) {
  WindowSet w = window_of(test::walking_motion(240, 1.2, 0.4));
  MotionMetrics m = motion_metrics(w, w.data, unit_norm()), r = reference_metrics(w);
  EXPECT_NEAR(m.mpjpe_cm, 0, 1e-9);
  EXPECT_NEAR(m.mac_cm, 0, 1e-6);
  EXPECT_NEAR(m.msd_cm2, r.msd_cm2, 1e-9);
  EXPECT_GT(r.msd_cm2, 1.0) << "a 1.2 m/s walk moves 2 cm a frame";
  EXPECT_FALSE(r.has_reference);
}

TEST(Metrics, AConstantJointOffsetIsItsMpjpe) {
  WindowSet w = window_of(test::walking_motion(240));
  MatrixF p = w.data;
  p.col(3 + 3 * kHead).array() += 0.03f;  // 3 cm to the left on one joint of 21
  p.col(4 + 3 * kHead).array() += 0.04f;  // and 4 cm up: 5 cm in all
  MotionMetrics m = motion_metrics(w, p, unit_norm());
  EXPECT_NEAR(m.mpjpe_cm, 5.0 / kJoints, 1e-4);
  EXPECT_NEAR(m.mae_cm, 7.0 / 63, 1e-4);
  EXPECT_NEAR(m.mac_cm, 0, 1e-4) << "a constant offset has no acceleration";
}

TEST(Metrics, ASlidingPlantedFootSkates) {
  JointMotion m = test::walking_motion(240, 0.0, 0.0);  // walking in place
  JointMotion slide = m;
  for (int f = 0; f < slide.frames(); ++f) {
    slide.at(f, kLToe).y = 0.01;
    slide.at(f, kLToe).x += f * (1.0 / 60);  // 1 m/s sideways while below 5 cm
  }
  MotionMetrics still = reference_metrics(window_of(m)), sliding = reference_metrics(window_of(slide));
  EXPECT_GT(sliding.skate_ratio, still.skate_ratio);
  EXPECT_GT(sliding.skate_cm_s, still.skate_cm_s + 20);
}

TEST(Metrics, HoveringFeetEscapeTheSkateMeasureAndFeetDownShowsIt) {
  // The same sliding toe 10 cm higher: it no longer counts as skating, and
  // the share of foot frames below 5 cm drops by exactly its frames.
  JointMotion m = test::walking_motion(240, 0.0, 0.0);
  JointMotion low = m, high = m;
  for (int f = 0; f < m.frames(); ++f) {
    low.at(f, kLToe).y = 0.01;
    high.at(f, kLToe).y = 0.11;
    low.at(f, kLToe).x += f * (1.0 / 60);
    high.at(f, kLToe).x += f * (1.0 / 60);
  }
  MotionMetrics a = reference_metrics(window_of(low)), b = reference_metrics(window_of(high));
  EXPECT_LT(b.skate_cm_s, a.skate_cm_s - 20) << "the hovering toe is not measured";
  EXPECT_NEAR(a.feet_down - b.feet_down, 0.25, 1e-9) << "one foot joint of four, every frame";
  EXPECT_GT(a.feet_down, 0.25);
}

// Short clips are padded to a window by repeating the end frame, velocity
// included: a sliding statue. The metrics must only see the real frames.
TEST(Metrics, PaddingOfShortClipsIsLeftOut) {
  DatasetClip c;
  c.features = compute_features(test::walking_motion(100, 1.5));
  std::vector<DatasetClip> clips{c};
  WindowSet padded = make_windows(clips, {0});
  ASSERT_EQ(padded.valid, std::vector<int>{100});
  WindowSet real = window_of(test::walking_motion(100, 1.5));
  MotionMetrics a = reference_metrics(padded), b = reference_metrics(real);
  EXPECT_NEAR(a.skate_ratio, b.skate_ratio, 1e-9);
  EXPECT_NEAR(a.msd_cm2, b.msd_cm2, 1e-6);
  MatrixF p = padded.data;
  p.bottomRows(140).array() += 1.0f;  // garbage in the padding does not count
  EXPECT_NEAR(motion_metrics(padded, p, unit_norm()).mpjpe_cm, 0, 1e-9);
}

// GMD's calculate_skating_ratio on a clip built by hand: 61 frames at 60 fps
// are 21 at 20 fps, 20 pairs. The left toe slides at 0.6 m/s over pairs 0-9
// and then stands; the right over pairs 4-15, lifted to 6 cm at 20 fps frame
// 11. A pair skates when its own speed and the 5-pair mean (zeros past the
// ends) both exceed 0.5 m/s: the left's mean is 0.36, 0.48 over pairs 0, 1
// and 8, 9, so it skates over 2-7; the right over 6-13 less 10 and 11 (not in
// contact). Either toe: pairs 2-9, 12, 13, ten of twenty. Frames between the
// 20 fps ones jitter and must not count.
TEST(Metrics, GmdSkateRatioOfAHandBuiltClip) {
  const int frames = 61;
  std::vector<Vec3> world(size_t(frames) * kJoints, Vec3(0.0, 1.0, 0.0));
  auto toe_x = [](int pair20, int first, int last) {  // x after pair20 pairs, sliding 0.6 m/s over [first, last]
    double x = 0;
    for (int i = 0; i < pair20; ++i) x += (i >= first && i <= last) ? 0.6 / 20 : 0.0;
    return x;
  };
  for (int f = 0; f < frames; ++f) {
    Vec3& l = world[size_t(f) * kJoints + kLToe];
    Vec3& r = world[size_t(f) * kJoints + kRToe];
    if (f % 3) {
      l = Vec3(5.0 * (f % 2), 0.0, 0.0), r = Vec3(0.0, 0.0, -3.0 * (f % 2));  // between 20 fps frames
      continue;
    }
    const int i = f / 3;
    l = Vec3(toe_x(i, 0, 9), 0.01, 0.0);
    r = Vec3(0.0, i == 11 ? 0.06 : 0.02, toe_x(i, 4, 15));
  }
  GmdSkating g = gmd_skating(world, frames);
  EXPECT_EQ(g.pairs, 20);
  EXPECT_EQ(g.skating, 10);
  EXPECT_DOUBLE_EQ(smoothness_metrics(world, frames).skate_ratio_gmd, 0.5);
  // Ankles and heels are not the figure's joints: sliding them changes nothing.
  for (int f = 0; f < frames; ++f) world[size_t(f) * kJoints + kLAnkle] = Vec3(f * 0.05, 0.01, 0.0);
  EXPECT_EQ(gmd_skating(world, frames).skating, 10);
  // Below two 20 fps frames there is no pair to score.
  EXPECT_EQ(gmd_skating(world, 3).pairs, 0);
  EXPECT_EQ(gmd_skating(world, 4).pairs, 1);
}
