// The SMPL family's skeletons, one table each: which joints a body file has,
// in what order, and their parents.
//   SMPL    24 joints: the 22 body joints, then l_hand and r_hand (Loper et
//           al. 2015); strider's own body is one
//   SMPL+H  52: the 22 body joints, then 15 per hand in MANO's order, index,
//           middle, pinky, ring, thumb, three each (Romero et al. 2017; the
//           body AMASS fits)
//   SMPL-X  55: the 22 body joints, jaw, l_eye, r_eye, then the hands as in
//           SMPL+H (Pavlakos et al. 2019)
// Joints 0–21 are the same in all three, so one pose of the body carries
// across; the other joints carry across by name (a SMPL-X hand on a SMPL+H
// body). Where the 21-joint clip of DESIGN.md needs SMPL's hand joint (the
// hand tips hang one hand length past it), SMPL+H and SMPL-X use the middle
// finger's first joint, which sits where SMPL's does.
#pragma once
#include <string>
#include <vector>

namespace strider {

enum class BodyFamily { Smpl, SmplH, SmplX };

struct BodyLayout {
  BodyFamily family;
  std::string name;                // "SMPL", "SMPL+H", "SMPL-X"
  std::vector<int> parents;        // root -1, each parent before its child
  std::vector<std::string> names;  // strider's joint names: l_hip, l_index1, jaw, ...
  int hand[2];                     // the joints that stand for SMPL's l_hand, r_hand
  int joints() const { return int(parents.size()); }
};

const BodyLayout& body_layout(BodyFamily family);
// The layout with that many joints, or nullptr.
const BodyLayout* body_layout_with_joints(int joints);
// "24 (SMPL), 52 (SMPL+H) or 55 (SMPL-X)", for messages.
std::string body_layout_joint_counts();

// For each joint of `to`, the index in `from` of its name, or -1.
std::vector<int> joints_by_name(const std::vector<std::string>& from, const BodyLayout& to);

}  // namespace strider
