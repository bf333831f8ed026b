// strider's own default body, generated from code (`strider body generate`
// writes smpl/strider_neutral.npz): an adult of neutral build in a T-pose
// (arms along ±X, facing +Z, feet on y = 0), in the official SMPL layout.
//
// Proportions: segment lengths as fractions of stature H from Drillis and
// Contini (1966), as tabulated in D. A. Winter, Biomechanics and Motor
// Control of Human Movement (4th ed., 2009), Fig. 4.1: shoulder 0.818 H,
// chin 0.870 H, hip (greater trochanter) 0.530 H, knee 0.285 H, ankle
// 0.039 H; upper arm 0.186 H, forearm 0.146 H, hand 0.108 H; shoulder width
// 0.259 H, hip width 0.191 H, foot length 0.152 H. Girths are this
// project's choice for a neutral adult (documented in smpl/README.md).
//
// Surface: a smooth union (polynomial smooth-min, 3 cm) of tapered capsules
// and ellipsoids, one group per body part, meshed by Surface Nets and Taubin
// smoothing (body/surface_mesh.h): closed, and smooth where parts meet.
// Blend weights: per vertex, the distance d_j to each SMPL bone segment;
// w_j ∝ exp(−((d_j − d_min)/σ)²) with σ = 2.5 cm over the nearest bone, its
// parent and its children (so the legs never pull on each other), the 4
// largest kept, those under 0.5 % of the largest dropped, normalized. Joint regressor: per joint, the vertices within
// 12 cm that its bone or its parent's bone owns, Gaussian-weighted, then
// minimally corrected so the rest-pose joint is reproduced exactly.
// Shapes: 8 linear displacement fields per unit β (height, weight, shoulder
// width, hip width, leg length, arm length, torso length, belly).
#pragma once
#include "body/body_model.h"

namespace strider {

struct NeutralBodyOptions {
  double height = 1.70;   // m
  double cell = 0.016;    // meshing grid, m (about 9,000 vertices)
  int smoothing = 8;      // Taubin iterations
};

BodyModel generate_neutral_body(const NeutralBodyOptions& options = {});

// The 24 rest joints the generator builds the body around (the regressor
// reproduces them on the generated template).
std::array<Eigen::Vector3d, kSmplJoints> neutral_rest_joints(double height);

}  // namespace strider
