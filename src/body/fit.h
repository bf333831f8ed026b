// Fitting an SMPL-style body to the 21 joints of a motion (DESIGN.md).
//   correspondence (SMPL ← 21): pelvis ← hips, hips, knees, ankles ← heels,
//     feet ← toes, spine1 ← lower_back, spine3 ← spine, neck, head,
//     shoulders, elbows, wrists; hands aim at the hand tips (direction only:
//     SMPL's hand joint sits mid-hand). spine2 and the collars have no
//     target: spine2 follows the spine1 → spine3 direction, and the collars
//     aim at the shoulders from where spine3 puts them.
//   shape, once per sequence: β (Gauss–Newton, 8 iterations, a small ridge
//     toward 0) so the body's bone lengths match the motion's mean ones
//   pose, per frame: the root from the hip line and the spine, placed so
//     the centroid of pelvis and hips meets the targets'; every other
//     bone the shortest swing from its parent's frame onto the target
//     direction (twist inherited down the chain), spine3 twisted to the
//     shoulder line, shoulders and hips twisted so the elbow and knee hinges
//     lie across the plane their limb bends in (straight limbs: the arm keeps
//     the swing's twist, the leg the pelvis's); then local rotations
//     R_j = G_parentᵀ G_j, refined by a
//     few Levenberg–Marquardt steps on the joint positions
#pragma once
#include <vector>

#include "body/skinning.h"
#include "motion/joints.h"

namespace strider {

// For each of the 21 joints, the SMPL joint that stands for it (hand tips: -1).
extern const std::array<int, kJoints> kSmplOf21;
// Where a posed body puts one of the 21 joints: its SMPL joint, or for a hand
// tip one hand length (wrist to hand joint) past the hand joint (SMPL+H's
// and SMPL-X's: the middle finger's first joint, body/body_layouts.h).
Eigen::Vector3d joint21_of(const BodyModel& body, const PosedBody& posed, int joint21);

// fit_shape, fit_pose and refine_pose take a 24-joint body; fit_body takes
// any, and fits a SMPL+H or SMPL-X body as the SMPL body inside it
// (body/smpl_core.h), its extra joints unrotated.

std::vector<double> fit_shape(const BodyModel& body, const JointMotion& motion);
BodyPose fit_pose(const BodyModel& body, const BodyShape& shape, const JointMotion& motion, int frame);
// Per-sequence marker offsets: where each of the 21 targets sits in the frame
// of its SMPL joint (mocap skeletons do not put joints where SMPL does: the
// CMU root is on the hip line, SMPL's pelvis above it). Zero: the joint itself.
using MarkerOffsets = std::array<Eigen::Vector3d, kJoints>;
MarkerOffsets zero_offsets();

// Levenberg–Marquardt refinement of a pose toward the frame's targets
// (fit_pose ends with it): numeric Jacobian over the 24 rotations
// (R_j·exp([δ_j])) and the translation, damped so undetermined twists stay;
// the body's markers are each joint plus its offset turned with the joint.
void refine_pose(const BodyModel& body, const BodyShape& shape, const JointMotion& motion, int frame, BodyPose& pose,
                 const MarkerOffsets& offsets, int iterations = 4);

struct BodyFit {
  std::vector<double> betas;
  std::vector<BodyPose> poses;  // per frame
  MarkerOffsets offsets = zero_offsets();
  double mean_error_m = 0, max_error_m = 0;  // fitted markers vs their 21-joint targets, before the soles go down
  double floor_shift_max_m = 0;              // largest vertical move that put the planted soles on the floor
};
// Shape, then poses; with `markers`, three rounds of estimating the offsets
// (the mean target in each joint's frame, over the sequence) and refining
// the poses with them.
// Temporal smoothing after the per-frame fits: a Gaussian of `smooth_sigma`
// frames over every local rotation (and the translation), then
// `refine_after_smoothing` LM steps per frame back onto the targets.
// Last, the planted soles are put on the floor (body/sole_contact.h).
struct FitOptions {
  double smooth_sigma = 1.5;
  int refine_after_smoothing = 2;
  bool soles_on_floor = true;
};

// `fixed_betas`, when given, replaces the shape fit (a user-chosen body shape).
BodyFit fit_body(const BodyModel& body, const JointMotion& motion, bool markers = true,
                 const std::vector<double>* fixed_betas = nullptr, const FitOptions& options = {});

// The smoothing fit_body applies (exposed for tests).
void smooth_poses(std::vector<BodyPose>& poses, double sigma);

}  // namespace strider
