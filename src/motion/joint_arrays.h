// Joint positions as motion-generation research writes them: a NumPy .npy
// array of world positions, shaped (T, J, 3), (J, 3, T), or a batch
// (N, J, 3, T) / (N, T, J, 3) of which one sample is read, in a joint layout
// (motion/joint_layouts.h: cmu21, smpl22, smpl24, h36m17, h36m32, or a TOML
// file), or MDM's pickled results.npy. The rate is the layout's unless given;
// the up axis (Y or Z) and the units (m, cm, mm) are read off the body (head
// above the feet, leg length) unless given. The decisions are logged in one
// line (docs/bring-your-own.md).
#pragma once
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "motion/joint_layouts.h"
#include "motion/joints.h"

namespace strider {

struct JointArrayOptions {
  std::string layout;          // a layout name or a TOML layout file ("": the layout whose joint count matches)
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
