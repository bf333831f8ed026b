// Metrics of any motion, alone or against a ground truth: what
// `strider metrics` reports (docs/bring-your-own.md), the same definitions
// as `strider eval` (synth/metrics.h, synth/synthesis_eval.h) plus jerk,
// ground penetration and float, over whole clips at 60 fps.
//   mpjpe_cm        root-local joint error (thesis §4.3.1), as eval's MPJPE
//   world_mpjpe_cm  world joint error after the chosen alignment:
//                   none        positions as the files place them
//                   root        the motion moved (yaw + ground translation)
//                               so its first root frame is the truth's
//                   procrustes  the yaw + ground translation that minimize
//                               the error over every frame (2-D Kabsch)
//   mae_cm/rmse_cm  over the 63 root-local joint coordinates
//   mac_cm          acceleration error, both placed at the same start
//   jerk_cm         mean ‖p(t+2) − 3p(t+1) + 3p(t) − p(t−1)‖, cm/frame³
//   penetration_cm  mean depth of heel and toe joints below y = 0
//   float_cm        mean height of the lowest heel or toe above the 5 cm
//                   at which skating counts a foot as down (0 while one is)
//   control         achieved vs the truth's sideways / forward speed and turn
// Frames beyond the shorter of motion and truth are left out.
#pragma once
#include <string>

#include "motion/features.h"
#include "synth/metrics.h"
#include "synth/synthesis_eval.h"

namespace strider {

enum class Alignment { none, root, procrustes };
// "none" | "root" | "procrustes"; false for anything else.
bool parse_alignment(const std::string& text, Alignment& out);

struct ClipMetrics {
  int frames = 0;          // frames scored
  bool has_truth = false;  // false: only the truth-free metrics are set
  MotionMetrics motion;    // msd, accel, skating, feet down always; errors with a truth
  double world_mpjpe_cm = 0, jerk_cm = 0, penetration_cm = 0, float_cm = 0;
  ControlFollowing control;
};

// `truth` may be null. Both at 60 fps (features are).
ClipMetrics clip_metrics(const Features& motion, const Features* truth, Alignment align = Alignment::root);

// World joints of `motion` moved rigidly (yaw about +Y, then ground
// translation) onto `truth` as `align` says (procrustes: same frame counts).
std::vector<Vec3> aligned_world_joints(const Features& motion, const Features& truth, Alignment align);

}  // namespace strider
