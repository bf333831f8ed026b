// AMASS motions (.npz: `poses` (N, 72 | 156 | 165) axis-angle per joint,
// `trans` (N, 3), `betas`, `mocap_framerate` or `mocap_frame_rate`; Z up),
// read as SMPL poses at 60 fps in strider's Y-up world, and as the 21 joints
// everything else in strider takes (so AMASS ground truth works where CMU
// does).
//   the file's joints go to the body's by name (body/body_layouts.h): the
//   22 body joints always, SMPL's hand joints, SMPL+H's and SMPL-X's
//   fingers, SMPL-X's jaw and eyes where the body has them; poses come
//   whole (`poses`) or apart (`root_orient` + `pose_body` [+ `pose_hand`,
//   `pose_jaw`, `pose_eye`]; `global_orient` + `body_pose` [+
//   `left_hand_pose`, `right_hand_pose`, `jaw_pose`, `leye_pose`,
//   `reye_pose`]). PCA hand coefficients are left out with a warning
//   Z up → Y up: world' = C·world with C = rotation of −90° about X, so
//   R_root' = C·R_root and the root translation follows
//   60 fps: rotations slerped, translations lerped between source frames
//   the file's betas shape the body only when they are the body's
//   (amass_betas_for): an official model (SMPL, SMPL+H, SMPL-X) takes
//   those of a file of its family (from the poses' width or parts), up to
//   its number of shape directions; strider's own body (it names its
//   shapes) takes exactly as many as it has (a file strider wrote for it).
//   AMASS's 16 (SMPL+H) or 10 (SMPL) are read and not applied to it (β = 0)
//   the root lands at C·(J0(β) + trans), J0(β) the shaped body's root
#pragma once
#include <filesystem>
#include <optional>
#include <vector>

#include "body/skinning.h"
#include "motion/joints.h"

namespace strider {

struct AmassMotion {
  double source_fps = 0;
  std::vector<BodyPose> poses;  // 60 fps, Y up; translation as BodyPose defines it
  std::vector<double> betas;    // as stored (applied only when they are the body's: amass_betas_for)
  std::optional<BodyFamily> family;  // what the file's poses say they are, when they do
};

bool is_amass_npz(const std::filesystem::path& path);
// `body` gives the rest joints the translation is expressed against;
// `fps_if_missing` (> 0) is the rate of a file that stores none (the CLI's
// --array-fps, a shot's `array_fps`); a file's own rate wins.
AmassMotion read_amass(const std::filesystem::path& path, const BodyModel& body, double fps_if_missing = 0);
// The file's betas if they are `body`'s (above), else β = 0; as many as the body's shapes.
std::vector<double> amass_betas_for(const BodyModel& body, const AmassMotion& motion);
// The 21 joints of DESIGN.md for each frame (hand tips one hand length past
// the hand joint), on `body` shaped by amass_betas_for.
JointMotion amass_joints(const BodyModel& body, const AmassMotion& motion, const std::string& name);

// Fitted SMPL parameters as AMASS lays them out, for tools that read AMASS
// (aitviewer, SMPL viewers, numpy): `poses` (N, 3J) axis-angles (72 for
// strider's body, 156 for a SMPL+H one), `trans` (N, 3), Z up,
// `mocap_framerate`, and `betas`, the fit's shape in `body`'s space,
// written atomically and compressed. read_amass reads the poses back
// exactly.
void write_amass(const std::filesystem::path& path, const BodyModel& body, const std::vector<BodyPose>& poses,
                 const std::vector<double>& betas, double fps);

}  // namespace strider
