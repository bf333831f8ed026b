// Shaping and posing an SMPL-style body (Loper et al. 2015, eq. 1–4):
//   shape:  v_s = v_template + shapedirs · β,   J = J_regressor · v_s
//   pose:   G_j = G_parent(j) · [R_j | J_j − J_parent(j)]   (G_root = [R_0 | J_0 + t])
//           A_j = G_j · [I | −J_j]                           (rest joint to posed)
//           v_p = v_s + posedirs · vec(R_1..23 − I)           (when the model has them)
//           v   = Σ_j weights(v, j) · A_j · v_p               (linear blend skinning)
// Vertex normals are area-weighted face normals, normalized. Multi-threaded
// over vertices (OpenMP); results do not depend on the thread count.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "body/body_model.h"

namespace strider {

struct BodyShape {
  MatrixXdR vertices;                                 // (V, 3) shaped rest pose
  std::array<Eigen::Vector3d, kSmplJoints> joints;    // rest joints
};

// β beyond the model's B is an error; missing ones are 0.
BodyShape shape_body(const BodyModel& body, const std::vector<double>& betas);

struct BodyPose {
  std::array<Eigen::Matrix3d, kSmplJoints> rotations;  // local, relative to the rest pose
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // added to the root joint
  BodyPose() { rotations.fill(Eigen::Matrix3d::Identity()); }
};

struct PosedBody {
  MatrixXdR vertices, normals;                             // (V, 3)
  std::array<Eigen::Vector3d, kSmplJoints> joints;         // posed joints
  std::array<Eigen::Matrix3d, kSmplJoints> global_rotations;
};

// World transforms of the joints: G_j (rotation and posed joint position).
void pose_joints(const BodyModel& body, const BodyShape& shape, const BodyPose& pose, PosedBody& out);
// pose_joints, then skinning and normals.
void pose_body(const BodyModel& body, const BodyShape& shape, const BodyPose& pose, PosedBody& out);

void vertex_normals(const MatrixXdR& vertices, const Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>& faces,
                    MatrixXdR& normals);

}  // namespace strider
