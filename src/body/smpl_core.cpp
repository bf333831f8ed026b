#include "body/smpl_core.h"

#include "core/check.h"

namespace strider {

namespace {
constexpr int kBodyJoints = 22;  // the joints SMPL, SMPL+H and SMPL-X share

// The core joint each of the body's joints moves with: itself for 0–21 and
// the hand stand-ins, else the nearest such ancestor (a finger's wrist
// counts as its hand).
std::vector<int> core_joint_of(const BodyModel& body) {
  const BodyLayout& l = body.layout();
  std::vector<int> of(size_t(body.joints()), -1);
  for (int j = 0; j < body.joints(); ++j) {
    if (j < kBodyJoints) of[size_t(j)] = j;
    else if (j == l.hand[0]) of[size_t(j)] = kLHand;
    else if (j == l.hand[1]) of[size_t(j)] = kRHand;
    else {
      const int parent = of[size_t(body.parents[size_t(j)])];
      of[size_t(j)] = parent == kLWristS ? kLHand : parent == kRWristS ? kRHand : parent;
    }
  }
  return of;
}
}  // namespace

BodyModel smpl_core(const BodyModel& body) {
  if (body.joints() == kSmplJoints) return body;
  const BodyLayout& l = body.layout();
  BodyModel core;
  core.v_template = body.v_template;
  core.faces = body.faces;
  core.shapedirs = body.shapedirs;
  core.shape_names = body.shape_names;
  core.source = body.source;
  core.family = BodyFamily::Smpl;
  core.parents = body_layout(BodyFamily::Smpl).parents;
  const std::vector<int> of = core_joint_of(body);
  core.weights = MatrixXdR::Zero(body.vertices(), kSmplJoints);
  for (int j = 0; j < body.joints(); ++j) core.weights.col(of[size_t(j)]) += body.weights.col(j);
  core.j_regressor.resize(kSmplJoints, body.vertices());
  core.j_regressor.topRows(kBodyJoints) = body.j_regressor.topRows(kBodyJoints);
  core.j_regressor.row(kLHand) = body.j_regressor.row(l.hand[0]);
  core.j_regressor.row(kRHand) = body.j_regressor.row(l.hand[1]);
  if (body.posedirs.size()) {
    core.posedirs = MatrixXdR::Zero(body.posedirs.rows(), 9 * (kSmplJoints - 1));
    core.posedirs.leftCols(9 * (kBodyJoints - 1)) = body.posedirs.leftCols(9 * (kBodyJoints - 1));
  }
  return core;
}

BodyPose pose_from_core(const BodyModel& body, const BodyPose& core) {
  STRIDER_CHECK(int(core.rotations.size()) == kSmplJoints, "a pose of SMPL's 24 joints");
  if (body.joints() == kSmplJoints) return core;
  BodyPose pose(body.joints());
  pose.translation = core.translation;
  for (int j = 0; j < kBodyJoints; ++j) pose.rotations[size_t(j)] = core.rotations[size_t(j)];
  for (int j = kBodyJoints; j < body.joints(); ++j) {
    const int parent = body.parents[size_t(j)];
    if (parent == kLWristS) pose.rotations[size_t(j)] = core.rotations[kLHand];
    if (parent == kRWristS) pose.rotations[size_t(j)] = core.rotations[kRHand];
  }
  return pose;
}

}  // namespace strider
