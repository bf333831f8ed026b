// Dataset clips the synth tests make themselves: a synthetic walk
// (motion/synthetic.h) as features, named like a CMU clip so its subject
// follows from the name.
#pragma once
#include <string>

#include "motion/features.h"
#include "motion/synthetic.h"
#include "synth/dataset.h"

namespace strider::test {

inline DatasetClip walking_clip(const std::string& name, int frames, double speed, double turn, bool stride_follows_speed = false) {
  DatasetClip c;
  c.name = name;
  c.subject = subject_of(name + ".npz");
  c.features = compute_features(walking_motion(frames, speed, turn, 0.3, Vec3(1.0, 0, -2.0), stride_follows_speed));
  return c;
}

}  // namespace strider::test
