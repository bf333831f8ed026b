#include "motion/joints.h"

namespace strider {

const std::array<int, kJoints> kParents = {-1, 0, 1, 2, 3, 0, 5, 6, 7, 0, 9,
                                           10, 11, 11, 13, 14, 15, 11, 17, 18, 19};
const std::array<const char*, kJoints> kJointNames = {
    "hips", "l_hip", "l_knee", "l_ankle", "l_toe", "r_hip", "r_knee",
    "r_ankle", "r_toe", "lower_back", "spine", "neck", "head", "l_shoulder",
    "l_elbow", "l_wrist", "l_hand_tip", "r_shoulder", "r_elbow", "r_wrist", "r_hand_tip"};
const std::array<int, kJoints> kMirror = {0, 5, 6, 7, 8, 1, 2, 3, 4, 9, 10,
                                          11, 12, 17, 18, 19, 20, 13, 14, 15, 16};

int joint_index(const std::string& name) {
  for (int j = 0; j < kJoints; ++j)
    if (name == kJointNames[j]) return j;
  return -1;
}

}  // namespace strider
