#include <gtest/gtest.h>

#include "motion/features.h"
#include "motion/synthetic.h"

using namespace strider;

TEST(Features, LayoutAndRootFrame) {
  JointMotion m = test::walking_motion(120, 1.2, 0.0);
  Features f = compute_features(m);
  ASSERT_EQ(f.frames(), 120);
  for (int t = 0; t < f.frames(); ++t) {
    EXPECT_EQ(f.row(t)[0], 0.0);
    EXPECT_EQ(f.row(t)[1], 0.0);
    EXPECT_EQ(f.row(t)[2], 0.0);
    // The hips sit above the root: local x, z near zero, y its height.
    EXPECT_NEAR(f.row(t)[3 + 0], 0.0, 0.02);
    EXPECT_NEAR(f.row(t)[3 + 1], 0.95, 1e-9);
    // The left hip is on the character's left: local +x.
    EXPECT_GT(f.row(t)[3 + 3 * kLHip], 0.05);
  }
}

TEST(Features, VelocitiesHaveTheDesignSigns) {
  // Forward at 1.2 m/s while turning left at 0.5 rad/s.
  Features f = compute_features(test::walking_motion(240, 1.2, 0.5));
  double vz = 0, vx = 0, yaw = 0;
  for (int t = 40; t < 200; ++t) {
    vz += f.row(t)[kFeatVelZ];
    vx += f.row(t)[kFeatVelX];
    yaw += f.row(t)[kFeatYaw];
  }
  EXPECT_NEAR(vz / 160 * 60, 1.2, 0.02);   // m/frame -> m/s
  EXPECT_NEAR(vx / 160 * 60, 0.0, 0.03);
  EXPECT_NEAR(yaw / 160 * 60, 0.5, 0.02);  // positive = turning left
}

TEST(Features, RoundTripFeaturesWorldFeatures) {
  JointMotion m = test::walking_motion(300, 1.4, -0.7);
  Features f = compute_features(m);
  JointMotion world = integrate_features(f);
  ASSERT_EQ(world.frames(), m.frames());
  double worst_world = 0;
  for (size_t i = 0; i < m.positions.size(); ++i)
    worst_world = std::max(worst_world, glm::length(world.positions[i] - m.positions[i]));
  EXPECT_LT(worst_world, 1e-5);
  Features again = compute_features(world);
  double worst = 0;
  for (size_t i = 0; i < f.values.size(); ++i) worst = std::max(worst, std::abs(again.values[i] - f.values[i]));
  EXPECT_LT(worst, 1e-5) << "features -> world -> features must agree to 1e-5 per value";
}

TEST(Contacts, SyntheticSteppingMotion) {
  // Left foot: planted for 40 frames, a 30-frame swing (lifted 20 cm, 1.5 m/s), planted again.
  JointMotion m;
  m.fps = 60;
  auto pose = test::standing_pose();
  const int n = 110;
  m.positions.resize(size_t(n) * kJoints);
  for (int f = 0; f < n; ++f) {
    double swing = f < 40 ? 0 : (f < 70 ? (f - 40) / 30.0 : 1.0);
    double lift = (f >= 40 && f < 70) ? 0.2 * std::sin(3.14159265 * swing) : 0.0;
    for (int j = 0; j < kJoints; ++j) {
      Vec3 p = pose[j];
      if (j == kLAnkle || j == kLToe) {
        p.z += 0.75 * swing;
        p.y += lift;
      }
      m.at(f, j) = p;
    }
  }
  auto c = detect_contacts(m);
  for (int f = 0; f < n; ++f) {
    bool planted = f < 38 || f > 72, swinging = f > 44 && f < 66;
    if (planted) {
      EXPECT_EQ(c[f][0], 1) << "left heel at frame " << f;
      EXPECT_EQ(c[f][1], 1) << "left toe at frame " << f;
    }
    if (swinging) {
      EXPECT_EQ(c[f][0], 0) << "left heel at frame " << f;
      EXPECT_EQ(c[f][1], 0) << "left toe at frame " << f;
    }
    EXPECT_EQ(c[f][2], 1) << "the right foot never moves";
    EXPECT_EQ(c[f][3], 1);
  }
}
