// Shaping and skinning: the rest pose is the template, shapes are linear,
// a rigidly weighted part moves rigidly, pose correctives add on, normals
// are unit and point out of the body.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "body/neutral_body.h"
#include "body/skinning.h"
#include "core/error.h"
#include "body/neutral_body_once.h"

using namespace strider;

TEST(Skinning, RestPoseIsTheTemplate) {
  const BodyModel& b = test::neutral_body();
  BodyShape s = shape_body(b, {});
  PosedBody p;
  pose_body(b, s, BodyPose(), p);
  EXPECT_LT((p.vertices - b.v_template).cwiseAbs().maxCoeff(), 1e-12);
  for (int j = 0; j < kSmplJoints; ++j) EXPECT_LT((p.joints[size_t(j)] - s.joints[size_t(j)]).norm(), 1e-12);
}

TEST(Skinning, ShapeDirectionsAreLinear) {
  const BodyModel& b = test::neutral_body();
  std::vector<double> a = {0.5, -1, 0, 2, 0, 0, 1, 0}, c = {1, 0.5, -1, 0, 0.3, 0, 0, 2}, sum(8);
  for (size_t i = 0; i < 8; ++i) sum[i] = a[i] + c[i];
  MatrixXdR da = shape_body(b, a).vertices - b.v_template, dc = shape_body(b, c).vertices - b.v_template;
  MatrixXdR ds = shape_body(b, sum).vertices - b.v_template;
  EXPECT_LT((ds - da - dc).cwiseAbs().maxCoeff(), 1e-12);
  MatrixXdR d2 = shape_body(b, {2.0}).vertices - b.v_template, d1 = shape_body(b, {1.0}).vertices - b.v_template;
  EXPECT_LT((d2 - 2 * d1).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_THROW(shape_body(b, std::vector<double>(9, 0.0)), InputError);
}

TEST(Skinning, RotatingTheRootTurnsTheWholeBodyRigidly) {
  const BodyModel& b = test::neutral_body();
  BodyShape s = shape_body(b, {});
  BodyPose pose;
  pose.rotations[kPelvis] = Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitY()).toRotationMatrix();
  pose.translation = Eigen::Vector3d(0.3, 0, -1);
  PosedBody p;
  pose_body(b, s, pose, p);
  const Eigen::Vector3d c = s.joints[kPelvis];
  for (int v = 0; v < b.vertices(); v += 97) {
    Eigen::Vector3d want = pose.rotations[kPelvis] * (b.v_template.row(v).transpose() - c) + c + pose.translation;
    ASSERT_LT((p.vertices.row(v).transpose() - want).norm(), 1e-9);
  }
}

TEST(Skinning, BendingAKneeMovesTheShinNotTheThigh) {
  const BodyModel& b = test::neutral_body();
  BodyShape s = shape_body(b, {});
  BodyPose pose;
  pose.rotations[kLKneeS] = Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  PosedBody p;
  pose_body(b, s, pose, p);
  const Eigen::Vector3d knee = s.joints[kLKneeS], hip = s.joints[kLHipS];
  int shin = 0, thigh = 0;
  for (int v = 0; v < b.vertices(); ++v) {
    Eigen::Vector3d r = b.v_template.row(v).transpose();
    if (r.x() < 0.02) continue;  // left leg only
    double moved = (p.vertices.row(v).transpose() - r).norm();
    if (r.y() < knee.y() - 0.12 && r.y() > 0.12) {
      EXPECT_GT(moved, 0.05) << "shin vertex " << v;
      ++shin;
    }
    if (r.y() > knee.y() + 0.12 && r.y() < hip.y() - 0.05) {
      EXPECT_LT(moved, 1e-9) << "thigh vertex " << v;
      ++thigh;
    }
  }
  EXPECT_GT(shin, 50);
  EXPECT_GT(thigh, 50);
  for (int v = 0; v < b.vertices(); ++v) ASSERT_NEAR(p.normals.row(v).norm(), 1.0, 1e-9);
}

TEST(Skinning, PoseCorrectivesAddOnWhenTheModelHasThem) {
  BodyModel b = test::neutral_body();
  b.posedirs = MatrixXdR::Zero(3 * b.vertices(), 207);
  // A head vertex (far from the rotated hip) moves up by 1 cm per unit of
  // (R − I)[0][0] of joint 1.
  int head = 0;
  b.weights.col(kHeadS).maxCoeff(&head);
  b.posedirs(3 * head + 1, 0) = 0.01;
  BodyShape s = shape_body(b, {});
  BodyPose pose;
  pose.rotations[1] = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  PosedBody with, without;
  pose_body(b, s, pose, with);
  BodyModel plain = test::neutral_body();
  pose_body(plain, s, pose, without);
  const double expected = 0.01 * (std::cos(0.5) - 1.0);
  Eigen::Vector3d delta = with.vertices.row(head) - without.vertices.row(head);
  EXPECT_NEAR(delta.y(), expected, 1e-12);
  EXPECT_NEAR(delta.norm(), std::abs(expected), 1e-12);
  EXPECT_LT((with.vertices.row(head + 1) - without.vertices.row(head + 1)).norm(), 1e-12);
}

TEST(Skinning, NormalsPointOutOfTheBody) {
  const BodyModel& b = test::neutral_body();
  PosedBody p;
  pose_body(b, shape_body(b, {}), BodyPose(), p);
  // Moving a little along the normal leaves the body: the point is farther
  // from the vertex's own bone than the vertex is, for nearly every vertex.
  int out = 0;
  for (int v = 0; v < b.vertices(); ++v) {
    Eigen::Vector3d x = p.vertices.row(v).transpose(), n = p.normals.row(v).transpose();
    int bone = 0;
    b.weights.row(v).maxCoeff(&bone);
    Eigen::Vector3d j = p.joints[size_t(bone)];
    out += (x + 0.01 * n - j).norm() > (x - j).norm();
  }
  EXPECT_GT(out, 0.97 * b.vertices());
}
