// Foot contacts: a foot joint touches the ground when it is low and slow.
// Heel = the ankle joint (about 8 cm above the floor when standing), toe =
// the toe joint (ball of the foot, about 3 cm). Speed is the central
// difference of the world position (m/s). A majority filter over `filter`
// frames removes one- and two-frame flicker. Thresholds are documented in
// docs/motion.md together with their agreement on the CMU set.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "motion/joints.h"

namespace strider {

struct ContactParams {
  double heel_height = 0.12;  // m above the clip's ground (ankle joint)
  double toe_height = 0.07;   // m (toe joint)
  double max_speed = 0.75;    // m/s
  int filter = 5;             // frames, odd; 1 disables
};

// Per frame: l_heel, l_toe, r_heel, r_toe in {0,1}.
std::vector<std::array<uint8_t, 4>> detect_contacts(const JointMotion& motion,
                                                    const ContactParams& params = {});

}  // namespace strider
