// The SMPL body inside a SMPL+H or SMPL-X one, for the fit (body/fit.h),
// which works on SMPL's 24 joints: joints 0–21, the layout's hand stand-ins
// (body/body_layouts.h) as l_hand and r_hand, and every other joint's
// skinning weight given to the nearest of those it hangs from (fingers to
// their hand, jaw and eyes to the head); the pose correctives of joints
// 1–21 are kept. With the extra joints unrotated both bodies skin every
// vertex alike (an unrotated joint moves as its parent does, and its
// corrective is 0), so a pose fitted on the core carries over to the full
// body with the extra joints at the identity.
#pragma once
#include "body/skinning.h"

namespace strider {

// A 24-joint body is its own core.
BodyModel smpl_core(const BodyModel& body);
// A core pose as a pose of `body`: joints 0–21 as they are, the core's hand
// rotations on each finger's first joint, every other joint unrotated.
BodyPose pose_from_core(const BodyModel& body, const BodyPose& core);

}  // namespace strider
