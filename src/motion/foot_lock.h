// Foot locking on joint positions: while a foot joint is in contact it stays
// where it landed (horizontally), and the leg follows by two-bone IK.
//   per contact run of a heel or toe: the lock point is the joint's ground
//     position (x, z) on the run's first frame; the joint's own height stays
//   blend: the pull toward the lock point rises over `blend` frames before
//     the run and falls over `blend` frames after it (smoothstep), so the
//     foot eases into and out of each plant
//   feet: with the heel locked the heel goes to its target; with only the toe
//     locked the whole foot moves with the toe; with both, both (foot length
//     kept); the ankle (heel joint) target is then reached by the knee
//   legs: two-bone IK hip → knee → ankle with the thigh and shin lengths of
//     the frame, the knee staying in the plane of hip, original knee and
//     target; a target out of reach is pulled back to the leg's full length
// The hips and everything above them are untouched. Joints are the 21 of
// DESIGN.md (hip 1/5, knee 2/6, heel 3/7, toe 4/8).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "motion/joints.h"

namespace strider {

struct FootLockOptions {
  int blend = 8;  // frames at 60 fps
};

struct FootLockReport {
  int runs = 0;             // contact runs locked (all four joints)
  double max_shift_m = 0;   // largest distance a foot joint was moved
};

FootLockReport lock_feet(JointMotion& motion, const std::vector<std::array<uint8_t, 4>>& contacts,
                         const FootLockOptions& options = {});

}  // namespace strider
