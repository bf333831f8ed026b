// AMASS motions (.npz: `poses` (N, 72 | 156 | 165) axis-angle per joint,
// `trans` (N, 3), `betas`, `mocap_framerate` or `mocap_frame_rate`; Z up),
// read as SMPL poses at 60 fps in strider's Y-up world, and as the 21 joints
// everything else in strider takes (so AMASS ground truth works where CMU
// does).
//   joints 0–21 are the first 66 values for every layout (SMPL+H and SMPL-X
//   put their hands after them); SMPL's own 72 also give the two hand joints
//   Z up → Y up: world' = C·world with C = rotation of −90° about X, so
//   R_root' = C·R_root and the root translation follows
//   60 fps: rotations slerped, translations lerped between source frames
//   the file's betas shape the body only when there are as many as the
//   body has shape directions (amass_betas_for): a file strider wrote for
//   this body, or an AMASS file read with the SMPL+H body it was made for;
//   AMASS's 16 (SMPL+H) or 10 (SMPL) against strider's 8 are read and not
//   applied (β = 0)
#pragma once
#include <filesystem>
#include <vector>

#include "body/skinning.h"
#include "motion/joints.h"

namespace strider {

struct AmassMotion {
  double source_fps = 0;
  std::vector<BodyPose> poses;  // 60 fps, Y up; translation as BodyPose defines it
  std::vector<double> betas;    // as stored (applied only when they are the body's: amass_betas_for)
};

bool is_amass_npz(const std::filesystem::path& path);
// `body` gives the rest joints the translation is expressed against.
AmassMotion read_amass(const std::filesystem::path& path, const BodyModel& body);
// The file's betas if they are `body`'s (as many as its shape directions), else β = 0.
std::vector<double> amass_betas_for(const BodyModel& body, const AmassMotion& motion);
// The 21 joints of DESIGN.md for each frame (hand tips one hand length past
// the hand joint), on `body` shaped by amass_betas_for.
JointMotion amass_joints(const BodyModel& body, const AmassMotion& motion, const std::string& name);

// Fitted SMPL parameters as AMASS lays them out, for tools that read AMASS
// (aitviewer, SMPL viewers, numpy): `poses` (N, 72) axis-angles, `trans`
// (N, 3), Z up, `mocap_framerate`, and `betas`, the fit's shape in `body`'s
// space (not SMPL+H's), written atomically and compressed. read_amass reads
// the poses back exactly (the translation against the root of `body` at β = 0,
// as it reads them).
void write_amass(const std::filesystem::path& path, const BodyModel& body, const std::vector<BodyPose>& poses,
                 const std::vector<double>& betas, double fps);

}  // namespace strider
