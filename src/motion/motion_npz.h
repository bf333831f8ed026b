// strider's motion .npz (numpy.load-able), written by `strider features`:
//   features      (N, 73) float32  DESIGN.md frame features
//   joints        (N, 21, 3) float32  world joint positions, metres, Y up
//   contacts      (N, 4) uint8     l_heel, l_toe, r_heel, r_toe
//   fps           ()  float64
//   parents       (21,) int32
//   joint_names   ()  str, comma separated
//   start_position (3,) float64, start_heading () float64: root placement of frame 0
//   source        ()  str, the file the motion came from (absolute when it is a file)
//   source_sha256 ()  str, that file's SHA-256 ("" when the source is no file)
#pragma once
#include <filesystem>

#include "motion/features.h"
#include "motion/joints.h"

namespace strider {

void write_motion_npz(const std::filesystem::path& path, const JointMotion& motion, const Features& features);

}  // namespace strider
