// Shaping and posing an SMPL-style body (Loper et al. 2015, eq. 1–4):
//   shape:  v_s = v_template + shapedirs · β,   J = J_regressor · v_s
//   pose:   G_j = G_parent(j) · [R_j | J_j − J_parent(j)]   (G_root = [R_0 | J_0 + t])
//           A_j = G_j · [I | −J_j]                           (rest joint to posed)
//           v_p = v_s + posedirs · vec(R_1..J−1 − I)          (when the model has them)
//           v   = Σ_j weights(v, j) · A_j · v_p               (linear blend skinning)
// Vertex normals are area-weighted face normals, normalized. Multi-threaded
// over vertices; results do not depend on the thread count. Every joint
// array is the body's length J (body/body_layouts.h).
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "body/body_model.h"

namespace strider {

struct BodyShape {
  MatrixXdR vertices;                                 // (V, 3) shaped rest pose
  std::vector<Eigen::Vector3d> joints;                // (J) rest joints
};

// β beyond the model's B is an error; missing ones are 0.
BodyShape shape_body(const BodyModel& body, const std::vector<double>& betas);

// Every rotation the identity: the rest pose of a body of `joints` joints.
struct BodyPose {
  std::vector<Eigen::Matrix3d> rotations;                 // (J) local, relative to the rest pose
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // added to the root joint
  explicit BodyPose(int joints = kSmplJoints) : rotations(size_t(joints), Eigen::Matrix3d::Identity()) {}
};

struct PosedBody {
  MatrixXdR vertices, normals;                             // (V, 3)
  std::vector<Eigen::Vector3d> joints;                     // (J) posed joints
  std::vector<Eigen::Matrix3d> global_rotations;           // (J)
};

// World transforms of the joints: G_j (rotation and posed joint position).
// A pose must have the body's J rotations (an internal error otherwise).
void pose_joints(const BodyModel& body, const BodyShape& shape, const BodyPose& pose, PosedBody& out);
// pose_joints, then skinning and normals.
void pose_body(const BodyModel& body, const BodyShape& shape, const BodyPose& pose, PosedBody& out);

void vertex_normals(const MatrixXdR& vertices, const Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>& faces,
                    MatrixXdR& normals);

}  // namespace strider
