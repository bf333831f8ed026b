// Motion metrics of DESIGN.md "Metrics" (thesis §4.3.1 plus locomotion ones),
// over 240-frame feature windows. World positions come from integrating each
// window's root velocities from the origin, the same for ground truth and
// reconstruction, so they share a start.
//   mpjpe_cm     mean root-local joint position error
//   mae/rmse     over all 73 normalized channels, and (cm) over the 63 joint channels
//   msd_cm2      mean squared frame-to-frame world joint displacement
//   mac_cm       mean acceleration error ‖â − a‖ vs ground truth, cm/frame²
//   accel_cm     mean acceleration magnitude ‖a‖ (ground truth has one too)
//   skate_cm_s   mean horizontal speed of heel and toe joints over frame pairs
//                1/20 s apart where the joint is below 5 cm in both frames
//   skate_ratio  share of those pairs faster than 0.5 m/s (at GMD's and
//                OmniControl's 20 fps, but per foot joint and per contact pair)
//   skate_ratio_gmd  the figure GMD, OmniControl and MotionLCM publish
//                (their calculate_skating_ratio): the two toes (SMPL joints
//                10, 11) at 20 fps; a pair of frames is in contact when both
//                heights are below 5 cm, and skates when the horizontal toe
//                speed exceeds 0.5 m/s both over the pair and as the 5-pair
//                mean centred on it (zeros past either end, as scipy's
//                uniform_filter1d mode='constant'); a pair counts when either
//                toe skates, over all pairs, in contact or not
//   feet_down    share of heel and toe frames below 5 cm: feet that hover
//                escape the skating measure, and this shows it (ground truth
//                has its own share to compare with)
#pragma once
#include <vector>

#include "synth/dataset.h"

namespace strider {

struct MotionMetrics {
  double mpjpe_cm = 0, mae_norm = 0, rmse_norm = 0, mae_cm = 0, rmse_cm = 0;
  double msd_cm2 = 0, mac_cm = 0, accel_cm = 0, skate_cm_s = 0, skate_ratio = 0, skate_ratio_gmd = 0, feet_down = 0;
  bool has_reference = true;  // false for ground truth itself (errors are 0 by definition)
};

// World joints (frames × 21) of one window of raw features (length × 73).
std::vector<Vec3> window_world_joints(const MatrixF& window);

// Metrics of `predicted` (raw feature units, laid out like truth.data)
// against the windows of `truth`, over each window's real frames only (the
// padding of short clips is left out). `norm` gives the normalized-unit errors.
MotionMetrics motion_metrics(const WindowSet& truth, const MatrixF& predicted, const Normalization& norm);
// Ground truth's own smoothness and skating (the error metrics are zero).
MotionMetrics reference_metrics(const WindowSet& truth);

// Smoothness, skating and feet down of world joints (frames × 21, any
// placement): msd_cm2, accel_cm, skate_cm_s, skate_ratio, skate_ratio_gmd,
// feet_down.
MotionMetrics smoothness_metrics(const std::vector<Vec3>& world, int frames);

// GMD's skating count of world joints (frames × 21 at 60 fps): `pairs` is
// the number of 20 fps frame pairs, `skating` those where a toe skates.
struct GmdSkating {
  long skating = 0, pairs = 0;
};
GmdSkating gmd_skating(const std::vector<Vec3>& world, int frames);

// Per-frame, per-joint root-local error of one window, cm: (length × 21).
MatrixF joint_errors_cm(const MatrixF& truth_window, const MatrixF& predicted_window);

}  // namespace strider
