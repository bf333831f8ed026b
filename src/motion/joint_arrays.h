// Joint positions as motion-generation research writes them: a NumPy .npy
// array of world positions, shaped (T, J, 3), (J, 3, T), or a batch
// (N, J, 3, T) / (N, T, J, 3) of which one sample is read, in a named joint
// layout (docs/bring-your-own.md):
//   cmu21   strider's 21 joints (joints.h), 60 fps
//   smpl22  the SMPL body joints in HumanML3D / MDM / T2M-GPT order, 20 fps
//   smpl24  the same plus SMPL's two hand joints, 30 fps (assumed)
// The rate is the layout's unless given; the up axis (Y or Z) and the units
// (m, cm, mm) are read off the body (head above the feet, leg length) unless
// given. The decisions are logged in one line. SMPL layouts put lower back,
// spine, shoulders etc. where strider's body fit does (body/fit.h kSmplOf21);
// hand tips come from the hand joints (smpl24) or 40 % of a forearm past the
// wrist (smpl22, which has none).
#pragma once
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "motion/joints.h"

namespace strider {

struct JointLayout {
  std::string name, description;
  int joints = 0;
  double fps = 0;  // the rate such arrays are written at
  // For each of the 21: the layout's joint that stands for it, or -1 for a
  // hand tip derived as described above.
  std::array<int, kJoints> source{};
  int l_hand = -1, r_hand = -1;  // hand joints for the tips (-1: from the forearm)
  // Writing: each of the layout's joints as the midpoint of two of the 21
  // (the same one twice where strider has that joint).
  std::vector<std::array<int, 2>> from21;
};

const std::vector<JointLayout>& joint_layouts();
// By name; null when unknown.
const JointLayout* find_joint_layout(const std::string& name);

struct JointArrayOptions {
  std::string layout;          // "" : the layout whose joint count matches
  double array_fps = 0;        // 0: the layout's rate
  std::string up;              // "", "y" or "z" ("": the body says)
  double metres_per_unit = 0;  // 0: guessed from the leg length
  int sample = 0;              // which motion of a batch
};

// The 21 joints at the file's rate, metres, Y up (not grounded, not resampled).
JointMotion read_joint_array(const std::filesystem::path& path, const JointArrayOptions& options = {});

// The motion as a (T, J, 3) float32 .npy in `layout` at `fps` (0: the
// layout's), metres, Y up, written atomically: what read_joint_array reads
// back. SMPL joints strider has none for sit between two of its joints
// (spine2 between lower back and spine, collars between neck and shoulders;
// smpl24's hands halfway from wrist to hand tip, so its tips read back exactly).
void write_joint_array(const std::filesystem::path& path, const JointMotion& motion, const JointLayout& layout, double fps = 0);

}  // namespace strider
