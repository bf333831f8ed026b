// The SMPL-style body model (DESIGN.md "Body .npz keys"), in the official
// SMPL layout so one loader reads strider's generated body and a user's own
// licensed SMPL, SMPL+H or SMPL-X .npz (smpl/README.md tells how to convert
// the pickle). J joints: 24 (SMPL), 52 (SMPL+H) or 55 (SMPL-X), in the
// order and with the parents of body/body_layouts.h:
//   v_template  (V, 3)        rest-pose vertices, metres, Y up, facing +Z
//   f           (F, 3)        triangles, counter-clockwise seen from outside
//   weights     (V, J)        linear blend skinning weights, rows sum to 1
//   J_regressor (J, V)        joints = J_regressor · vertices (dense)
//   shapedirs   (V, 3, B)     linear shape displacement per unit β (SMPL-X:
//                             its first 300 when it has 400, the last 100
//                             being expressions, else its first 10)
//   posedirs    (V, 3, 9(J−1)) optional pose correctives (9 of R − I per joint but the root)
//   kintree_table (2, J)      row 0 parents (root: -1, or 4294967295 as SMPL
//                             writes it), row 1 the joint ids 0..J−1
// Other keys (SMPL+H's priors, SMPL-X's landmarks) are read past.
#pragma once
#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "body/body_layouts.h"

namespace strider {

constexpr int kSmplJoints = 24;

enum SmplJoint {
  kPelvis = 0, kLHipS, kRHipS, kSpine1, kLKneeS, kRKneeS, kSpine2, kLAnkleS, kRAnkleS, kSpine3, kLFoot, kRFoot,
  kNeckS, kLCollar, kRCollar, kHeadS, kLShoulderS, kRShoulderS, kLElbowS, kRElbowS, kLWristS, kRWristS, kLHand, kRHand
};

using MatrixXdR = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct BodyModel {
  MatrixXdR v_template;                                      // (V, 3)
  Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor> faces;  // (F, 3)
  MatrixXdR weights;                                         // (V, J)
  MatrixXdR j_regressor;                                     // (J, V)
  MatrixXdR shapedirs;                                       // (3V, B): row 3v + axis
  MatrixXdR posedirs;                                        // (3V, 9(J−1)) or empty
  BodyFamily family = BodyFamily::Smpl;
  std::vector<int> parents = body_layout(BodyFamily::Smpl).parents;
  std::vector<std::string> shape_names;                      // optional, one per β (ours has them)
  std::string source;

  int vertices() const { return int(v_template.rows()); }
  int shapes() const { return int(shapedirs.cols()); }
  int joints() const { return int(parents.size()); }
  const BodyLayout& layout() const { return body_layout(family); }
};

// smpl/strider_neutral.npz under the working folder, else the one in the
// source tree strider was built from (so tools work from any folder).
std::filesystem::path default_body_path();

// Reads either layout; compressed (savez_compressed) or not; float32 or
// float64. Errors name the file and the key.
BodyModel read_body_npz(const std::filesystem::path& path);
// Writes the official layout (float64, faces int32, root parent -1), plus
// `shape_names` when present; atomically.
void write_body_npz(const std::filesystem::path& path, const BodyModel& body, bool compress = true);

}  // namespace strider
