// Fitting recovers bodies the test poses itself: their 21 joints in, the
// same shape and joint positions (within 5 mm) out.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "body/fit.h"
#include "body/neutral_body.h"
#include "body/neutral_body_once.h"

using namespace strider;

namespace {

Eigen::Matrix3d rot(double x, double y, double z) {
  return (Eigen::AngleAxisd(y, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(x, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(z, Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

// A walk-like pose for frame f, turning and moving.
BodyPose test_pose(int f) {
  const double t = f / 10.0, s = std::sin(t);
  BodyPose p;
  p.rotations[kPelvis] = rot(0.05 * s, 0.4 + 0.3 * t, 0.03 * s);
  p.translation = Eigen::Vector3d(0.2 * t, 0.02 * s, 0.5 * t);
  p.rotations[kLHipS] = rot(-0.5 * s, 0.1, 0.05);
  p.rotations[kRHipS] = rot(0.5 * s, -0.1, -0.05);
  p.rotations[kLKneeS] = rot(0.3 + 0.3 * s, 0, 0);
  p.rotations[kRKneeS] = rot(0.3 - 0.3 * s, 0, 0);
  p.rotations[kLAnkleS] = rot(-0.2 * s, 0, 0);
  p.rotations[kSpine3] = rot(0.1, 0.2 * s, 0);
  p.rotations[kLShoulderS] = rot(0.4 * s, 0.2, -1.2);
  p.rotations[kRShoulderS] = rot(-0.4 * s, -0.2, 1.2);
  p.rotations[kLElbowS] = rot(0, 0.8 + 0.2 * s, 0);
  p.rotations[kRElbowS] = rot(0, -0.8, 0);
  p.rotations[kNeckS] = rot(0.1 * s, 0.1, 0);
  return p;
}

// The 21 joints a motion would have for this posed body.
JointMotion joints_of(const BodyModel& b, const std::vector<double>& betas, int frames) {
  BodyShape s = shape_body(b, betas);
  JointMotion m;
  m.fps = 60;
  m.positions.resize(size_t(frames) * kJoints);
  for (int f = 0; f < frames; ++f) {
    PosedBody p;
    pose_joints(b, s, test_pose(f), p);
    for (int t = 0; t < kJoints; ++t) {
      Eigen::Vector3d x = joint21_of(b, p, t);
      m.at(f, t) = Vec3(x.x(), x.y(), x.z());
    }
  }
  return m;
}

}  // namespace

TEST(BodyFit, RecoversShapeAndJointsOfABodyPosedByTheTest) {
  const BodyModel& b = test::neutral_body();
  // Length-like shapes only: bone lengths do not decide girth or belly (the fit pulls those to 0).
  const std::vector<double> betas = {0.8, 0.0, -0.5, 0.4, 1.0, -0.7, 0.6, 0.0};
  JointMotion m = joints_of(b, betas, 30);
  BodyFit fit = fit_body(b, m);
  ASSERT_EQ(fit.poses.size(), 30u);
  // Measured 0.008 mm mean, 0.05 mm max (docs/body.md); the bounds leave a
  // margin of 10x for other CPUs and builds (issue 16: it was 2 mm).
  EXPECT_LT(fit.mean_error_m, 0.0001);
  EXPECT_LT(fit.max_error_m, 0.0005) << "every fitted joint within 0.5 mm of its target";
  RecordProperty("mean_error_mm", std::to_string(fit.mean_error_m * 1000));
  RecordProperty("max_error_mm", std::to_string(fit.max_error_m * 1000));
  // The bone lengths determine the length-like shapes.
  EXPECT_NEAR(fit.betas[0] * 0.03 * 1.70 + fit.betas[4] * 0.012 * 1.70, betas[0] * 0.03 * 1.70 + betas[4] * 0.012 * 1.70, 0.01);
}

TEST(BodyFit, TheRestPoseFitsToIdentity) {
  const BodyModel& b = test::neutral_body();
  BodyShape s = shape_body(b, {});
  JointMotion m;
  m.fps = 60;
  m.positions.resize(kJoints);
  PosedBody p;
  pose_joints(b, s, BodyPose(), p);
  for (int t = 0; t < kJoints; ++t) {
    Eigen::Vector3d x = joint21_of(b, p, t);
    m.at(0, t) = Vec3(x.x(), x.y(), x.z());
  }
  BodyPose fit = fit_pose(b, s, m, 0);
  for (int j = 0; j < kSmplJoints; ++j)
    EXPECT_LT((fit.rotations[size_t(j)] - Eigen::Matrix3d::Identity()).norm(), 1e-6) << body_layout(BodyFamily::Smpl).names[size_t(j)];
}

TEST(BodyFit, MarkerOffsetsAbsorbASkeletonThatPutsJointsElsewhere) {
  // Targets from another skeleton: the root 4 cm below SMPL's pelvis and the
  // shoulders 2 cm up, each fixed in its joint's frame.
  const BodyModel& b = test::neutral_body();
  JointMotion m = joints_of(b, {}, 30);
  BodyShape s = shape_body(b, {});
  for (int f = 0; f < m.frames(); ++f) {
    PosedBody p;
    pose_joints(b, s, test_pose(f), p);
    auto shift = [&](int t, int j, const Eigen::Vector3d& local) {
      Eigen::Vector3d d = p.global_rotations[size_t(j)] * local;
      m.at(f, t) += Vec3(d.x(), d.y(), d.z());
    };
    shift(kHips, kPelvis, {0, -0.04, 0});
    shift(kLShoulder, kLShoulderS, {0, 0.02, 0});
    shift(kRShoulder, kRShoulderS, {0, 0.02, 0});
  }
  BodyFit plain = fit_body(b, m, false), markers = fit_body(b, m, true);
  EXPECT_GT(plain.mean_error_m, 0.004);
  EXPECT_LT(markers.mean_error_m, 0.002);
  EXPECT_LT(markers.max_error_m, 0.005);
  EXPECT_NEAR(markers.offsets[kHips].y(), -0.04, 0.01) << "the offset found is the one put in";
}

namespace {

// Angle (radians) between two rotations.
double angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) { return Eigen::AngleAxisd(a.transpose() * b).angle(); }

// Limbs whose roots are twisted about their bones and whose elbows and knees
// flex about their anatomical hinges (elbows to the front, knees to the back).
BodyPose twisted_limbs_pose() {
  BodyPose p;
  p.rotations[kLShoulderS] = rot(0, 0, -1.1) * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitX()).toRotationMatrix();
  p.rotations[kRShoulderS] = rot(0, 0, 1.0) * Eigen::AngleAxisd(-0.5, Eigen::Vector3d::UnitX()).toRotationMatrix();
  p.rotations[kLElbowS] = Eigen::AngleAxisd(1.1, -Eigen::Vector3d::UnitY()).toRotationMatrix();
  p.rotations[kRElbowS] = Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitY()).toRotationMatrix();
  p.rotations[kLHipS] = rot(-0.6, 0.45, 0);
  p.rotations[kRHipS] = rot(-0.3, -0.35, 0);
  p.rotations[kLKneeS] = Eigen::AngleAxisd(0.9, Eigen::Vector3d::UnitX()).toRotationMatrix();
  p.rotations[kRKneeS] = Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return p;
}

}  // namespace

TEST(BodyFit, LimbTwistComesFromTheBendPlane) {
  // Joint positions alone do not fix a limb's twist; the bend plane does. The
  // fitted shoulders, hips, elbows and knees must match the true rotations,
  // and so must the skin.
  const BodyModel& b = test::neutral_body();
  BodyShape s = shape_body(b, std::vector<double>(size_t(b.shapes()), 0.0));
  BodyPose truth = twisted_limbs_pose();
  PosedBody p, q;
  pose_body(b, s, truth, p);
  JointMotion m;
  m.fps = 60;
  m.positions.resize(kJoints);
  for (int t = 0; t < kJoints; ++t) {
    Eigen::Vector3d x = joint21_of(b, p, t);
    m.at(0, t) = Vec3(x.x(), x.y(), x.z());
  }
  BodyPose fit = fit_pose(b, s, m, 0);
  for (int j : {kLShoulderS, kRShoulderS, kLElbowS, kRElbowS, kLHipS, kRHipS, kLKneeS, kRKneeS})
    EXPECT_LT(angle_between(fit.rotations[size_t(j)], truth.rotations[size_t(j)]), 0.12) << body_layout(BodyFamily::Smpl).names[size_t(j)];
  pose_body(b, s, fit, q);
  double worst = 0;
  for (Eigen::Index v = 0; v < p.vertices.rows(); ++v) worst = std::max(worst, (p.vertices.row(v) - q.vertices.row(v)).norm());
  EXPECT_LT(worst, 0.03) << "metres, worst vertex";
}

TEST(BodyFit, TemporalSmoothingRemovesJitterAndKeepsSteadyMotion) {
  // A steady turn of the elbow (a ramp) with twist jitter on the shoulder.
  std::vector<BodyPose> poses(40);
  for (int f = 0; f < 40; ++f) {
    poses[size_t(f)].rotations[kLElbowS] = Eigen::AngleAxisd(0.02 * f, -Eigen::Vector3d::UnitY()).toRotationMatrix();
    poses[size_t(f)].rotations[kLShoulderS] = Eigen::AngleAxisd(f % 2 ? 0.05 : -0.05, Eigen::Vector3d::UnitX()).toRotationMatrix();
    poses[size_t(f)].translation = Eigen::Vector3d(0.01 * f, 0, 0);
  }
  std::vector<BodyPose> smooth = poses;
  smooth_poses(smooth, 1.5);
  for (int f = 10; f < 30; ++f) {
    // The ramp and the steady walk stay where they were (a Gaussian keeps linear motion)...
    EXPECT_LT(angle_between(smooth[size_t(f)].rotations[kLElbowS], poses[size_t(f)].rotations[kLElbowS]), 1e-3) << f;
    EXPECT_NEAR(smooth[size_t(f)].translation.x(), 0.01 * f, 1e-9);
    // ...and the ±0.05 rad alternation all but vanishes.
    EXPECT_LT(Eigen::AngleAxisd(smooth[size_t(f)].rotations[kLShoulderS]).angle(), 0.005) << f;
  }
}
