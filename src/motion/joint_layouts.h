// Joint layouts of position arrays (docs/bring-your-own.md): which of an
// array's joints stands for each of strider's 21, and back. Built in:
//   cmu21   strider's 21 joints (joints.h), 60 fps
//   smpl22  the SMPL body joints in HumanML3D / MDM / T2M-GPT order, 20 fps
//   smpl24  the same plus SMPL's two hand joints, 30 fps
//   h36m17  Human3.6M's 17 evaluation joints (VideoPose3D order), 50 fps
//   h36m32  Human3.6M's full 32-joint skeleton, 50 fps
// and any other as a TOML file (read_joint_layout).
//
// Every joint is a point on the line through two of the other side's joints
// (JointBlend), which covers a joint itself, a midpoint (SMPL's spine2) and a
// point beyond a joint (a hand tip past the wrist, H3.6M's head top). Toes a
// layout lacks (h36m17) are derived from the leg and the hips' facing
// (derive_toe).
#pragma once
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "motion/joints.h"

namespace strider {

// a + at·(b − a): at 0 the joint a, at 1 the joint b, beyond either outside [0, 1].
struct JointBlend {
  int a = 0, b = 0;
  double at = 0;
};
constexpr int kDerivedToe = -1;  // JointBlend::a of a toe the layout lacks

struct JointLayout {
  std::string name, description;
  int joints = 0;
  double fps = 0;                  // the rate such arrays are written at
  std::vector<std::string> names;  // the layout's joints, in order
  // Reading: for each of the 21, where it lies among the layout's joints
  // (a == kDerivedToe: derived from the leg, derive_toe).
  std::array<JointBlend, kJoints> source{};
  // Writing: each of the layout's joints among the 21 (empty: the layout
  // is read only, as a TOML layout is).
  std::vector<JointBlend> from21;
};

const std::vector<JointLayout>& joint_layouts();
// By name; null when unknown.
const JointLayout* find_joint_layout(const std::string& name);
// Whether a layout option names a TOML layout file (ends in .toml, any case) rather than a built-in layout.
bool is_joint_layout_file(const std::string& layout);
// "cmu21 (21), smpl22 (22), ...": for messages.
std::string joint_layout_list();

// A layout from a TOML file (docs/bring-your-own.md, "Your own layout"):
//   name = "my model"                 # optional
//   fps = 30                          # the rate its arrays are written at
//   names = ["pelvis", "l_hip", ...]  # the array's J joints, in order
//   [joints]                          # each of the 21: a name, a 0-based index,
//   hips = "pelvis"                   # or [a, b, at], a point between two
//   lower_back = ["pelvis", "spine1", 0.5]
// Toes and hand tips may be left out (derived as for h36m17 and smpl22).
// Errors name the file, line and key.
JointLayout read_joint_layout(const std::filesystem::path& path);

// A toe the layout lacks: kToeOfShin × the shin ahead of the ankle,
// perpendicular to the shin in the plane of the shin and the hips' facing.
// Measured on CMU capture of training subjects (08_01, 08_03, 105_01, 105_05,
// 16_15; strider's ankle and toe joints), the toe lies 0.27 of a shin from
// the ankle, 0.24 forward and 0.004 along the shin on average: so a vertical
// shin puts the foot level. Positions in metres, Y up.
constexpr double kToeOfShin = 0.26;
Vec3 derive_toe(const Vec3& knee, const Vec3& ankle, const Vec3& l_hip, const Vec3& r_hip);

}  // namespace strider
