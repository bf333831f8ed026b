// Which joint of a source rig is which of the 21 (joints.h). A source entry is
// a joint name (its origin) or "Name:end" (its first child's origin, or its
// End Site when it has no child). Names match case-insensitively.
//
// A joint named "ns:Name" or "ns|Name" answers to "Name" (Mixamo's
// "mixamorig:" and other exporters' namespaces). An End Site of no length
// continues the bone before it (0.65 of it, a CMU hand's share of the
// forearm): Bandai's hands end so.
//
// Built in: the CMU ASF bones, the two public cgspeed BVH namings of the CMU
// skeleton ("3dsMax-friendly" and "MotionBuilder-friendly"), Bandai Namco's
// datasets, LAFAN1 (and Motion-Matching's), Mixamo and Unreal's mannequin
// (with fingers or without), and the iClone/Character Creator CC_Base rig;
// the first that fits is taken. Any other rig: a joint-map file
// (TOML, docs/joint-maps.md):
//   units = 0.01            # metres per file unit (optional; guessed otherwise)
//   [joints]
//   hips = "pelvis"
//   l_hand_tip = "hand_l:end"
#pragma once
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "motion/clip.h"
#include "motion/joints.h"

namespace strider {

struct RigMap {
  std::string name;
  std::array<std::string, kJoints> sources;
  std::array<int, kJoints> lines{};  // where a joint map file names each joint (0: built in)
  std::string file;                  // that file, for errors (empty: built in)
  double metres_per_unit = 0;        // 0: guess from the leg length
};

const std::vector<RigMap>& builtin_rigs();
RigMap read_joint_map(const std::filesystem::path& path);

// Source joints of `rig` that `skeleton` lacks (empty when the rig fits).
std::vector<std::string> missing_joints(const Skeleton& skeleton, const RigMap& rig);
// Fails when a joint map names source joints `skeleton` lacks: at the map's
// line of the first, listing them all.
void check_joint_map_fits(const Skeleton& skeleton, const RigMap& rig, const std::string& clip);
// The first built-in rig that fits; fails naming `file` and the joints the
// closest rig could not place.
const RigMap& detect_rig(const Skeleton& skeleton, const std::string& file);

// Metres per file unit from the rest leg length (hip to ankle), choosing
// among m, cm, mm, inch and the CMU unit the one giving an adult leg (~0.85 m).
double guess_metres_per_unit(const Skeleton& skeleton, const RigMap& rig);

// World positions of the 21 joints for every frame (no resampling, no grounding).
JointMotion extract_joints(const Clip& clip, const RigMap& rig);

}  // namespace strider
