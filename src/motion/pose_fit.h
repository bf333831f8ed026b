// Joint positions -> a rotational 21-joint skeleton (for BVH export).
// The hierarchy is the CMU/cgspeed "MotionBuilder" one, with zero-length
// helper joints (LHipJoint, RHipJoint, LowerBack, LeftShoulder,
// RightShoulder) so that every one of the 21 joints is aimed by exactly one
// rotation. Bone lengths are the clip's mean lengths; rest pose is a T-pose
// facing +Z. Each rotation is the shortest swing from the parent's frame onto
// the direction from where the skeleton put the joint to its child's target,
// so where the chain bends a joint does not inherit its parent's miss; what
// remains is the source's bone-length variation (reported by fit_error).
#pragma once
#include "motion/clip.h"
#include "motion/joints.h"

namespace strider {

Clip joints_to_clip(const JointMotion& motion);

struct FitError {
  double mean_m = 0, max_m = 0;
};
// Distance between the clip's 21 joints (after FK) and `motion`.
FitError fit_error(const Clip& clip, const JointMotion& motion);

}  // namespace strider
