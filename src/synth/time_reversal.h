// Backward walking from forward walks: a walk played backwards in time.
// The kinematics of backward walking are close to those of forward walking
// reversed in time (Grasso, Bianchi and Lacquaniti 1998, "Motor patterns for
// human gait: backward versus forward locomotion"): the same joint paths,
// toe-first landings. CMU's locomotion holds almost no backward walking (the
// training control reaches −0.41 m/s forward), so the footstep network and
// the control mappers extrapolate there; training on reversed walks gives
// them that half of the control space (docs/synthesis.md, "Backward").
#pragma once
#include <vector>

#include "motion/features.h"
#include "synth/dataset.h"

namespace strider {

// The same motion played from its last frame to its first, its features
// recomputed (velocities, facing, contacts) as for any clip.
Features time_reversed(const Features& features);

// Median forward speed (m/s) over the clip's frames.
double median_forward_speed(const Features& features);

// Walks are the clips whose median forward speed lies in this range: runs
// (about 3.3 m/s in CMU) played backwards are not a gait people use, and
// jumps or idles reversed teach a still control odd poses.
constexpr double kWalkMinSpeed = 0.3, kWalkMaxSpeed = 2.0;  // m/s

// The walks among `clips`, reversed: named "NAME~reversed", same subject and
// path, so a split by subject keeps each beside its source.
std::vector<DatasetClip> reversed_walks(const std::vector<DatasetClip>& clips);

}  // namespace strider
