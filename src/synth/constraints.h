// Constrained synthesis (issue 12; Holden et al. 2016 §7, their
// constraints.py): costs on a decoded feature sequence that a latent
// refinement through the frozen decoder drives down. Positions in cm, the
// root placed by the requested control (integrate_root), n frames:
//   W_tj = R_t · P_tj + T_t          world joint j at frame t (P root-local)
//   skate   mean |W_{t+1,i} − W_{t,i}|²  over foot joints i (heels, toes)
//           planted at t and t+1: in contact by the square waves, or below
//           5 cm (DESIGN.md's skating gate; the set is fixed per evaluation,
//           its edges carry no gradient). Planted feet stay put in the world,
//           the root's translation and rotation included
//   ground  mean min(0, P_ti.y)²          feet above the floor
//   lift    mean min(10, max(0, P_ti.y − h_i))²  over foot joints in contact by the
//           square waves: a planted foot is on the floor, not hovering.
//           h_i is what the capture shows (ground truth's 90th percentile
//           while in contact: heel 8 cm, toe 3 cm; docs/synthesis.md). More
//           than 10 cm above h_i the foot is in the air: no pull. Frames
//           whose request was saturated are left out (targets.trusted)
//   clearance  mean max(0, 6 − P_ti.y)²  over foot joints the square waves
//           have in the air (trusted frames): a swinging foot clears the
//           floor instead of dragging through the skating gate. Without it
//           the skate term holds a dragging toe still in mid-stride
//   hips    mean (P_t,hips.x² + P_t,hips.z²)  the hips over the root: features
//           put the root at the hips' ground projection, so any offset is drift
//   hips_velocity  mean |Δ_t P_hips.xz|²  (cm/frame)²: the offset's change,
//           which is the error of the root velocity the body shows
//   facing  mean s_t², s = G_σ20 * sin φ_t, φ_t the angle of the local across
//           vector (l_shoulder − r_shoulder) + (l_hip − r_hip) from +x: the
//           body faces where the root faces, smoothed as features smooth it
//   root    mean Σ_k ((y_t,66+k − c_t,k) / std_k)²  the decoder's own root
//           channels agree with the request (normalized units)
//   bones   mean (|P_tj − P_t,parent(j)| − L_j)²  constant bone lengths L
// Each term is a mean over what it counts, so weights do not depend on length.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "motion/features.h"
#include "nn/tensor.h"
#include "synth/footsteps.h"

namespace strider {

using MatrixF = nn::Matrix<float>;

struct ConstraintWeights {
  double skate = 100, ground = 1, lift = 2, clearance = 2, hips = 1, hips_velocity = 200, facing = 10000, root = 1, bones = 1;
};

// The terms by name, for options and reports: one table, in the order above.
struct ConstraintTermInfo {
  const char* name;
  double ConstraintWeights::*weight;
};
constexpr ConstraintTermInfo kConstraintTerms[] = {
    {"skate", &ConstraintWeights::skate},   {"ground", &ConstraintWeights::ground},
    {"lift", &ConstraintWeights::lift},     {"clearance", &ConstraintWeights::clearance},
    {"hips", &ConstraintWeights::hips},     {"hips_velocity", &ConstraintWeights::hips_velocity},
    {"facing", &ConstraintWeights::facing}, {"root", &ConstraintWeights::root},
    {"bones", &ConstraintWeights::bones}};
// Sets the weight of term `name` from "NAME=VALUE"; false when the name is
// not a term or the value not a finite number ≥ 0.
bool set_constraint_weight(ConstraintWeights& w, const std::string& assignment);

struct ConstraintTerms {
  double skate = 0, ground = 0, lift = 0, clearance = 0, hips = 0, hips_velocity = 0, facing = 0, root = 0, bones = 0;
  double total(const ConstraintWeights& w) const {
    return w.skate * skate + w.ground * ground + w.lift * lift + w.clearance * clearance + w.hips * hips + w.hips_velocity * hips_velocity +
           w.facing * facing + w.root * root + w.bones * bones;
  }
};

// Lowest a swinging heel or toe may pass, cm: 1 cm above DESIGN.md's 5 cm
// skating gate, so feet in the air are not measured (or pulled) as planted.
constexpr double kSwingClearanceCm = 6;

// Highest a planted heel and toe (l_heel, l_toe, r_heel, r_toe) sit, cm.
constexpr std::array<double, 4> kPlantedFootCm = {8, 3, 8, 3};

struct ConstraintTargets {
  std::vector<RootFrame> root;                // n frames, from the control
  Contacts contacts;                          // n frames
  MatrixF control;                            // (n, 3) feature units
  std::array<float, 3> control_std{1, 1, 1};  // the autoencoder's std of channels 66..68
  std::array<double, kJoints> bone_cm{};      // L_j (cm) of joint j to its parent; [0] unused
  // Per frame: 0 where the request was saturated at the training range (or
  // not finite). FootstepNet's contacts mean nothing there, and pulling
  // feet down to them tears the body, so lift skips those frames. Empty:
  // every frame is trusted.
  std::vector<uint8_t> trusted;
};

// Targets for `control` (n, 3) from the root at the origin (costs do not
// depend on where the root starts).
ConstraintTargets constraint_targets(const MatrixF& control, const Contacts& contacts, const std::array<float, 3>& std);
// Per-bone median length (cm) over the frames of `seq` (n, 73 raw features).
std::array<double, kJoints> median_bone_lengths(const MatrixF& seq);

// The terms for `seq` (n, 73, raw feature units); with `grad`, also
// d(Σ w·term)/d seq (n, 73) in raw units.
ConstraintTerms constraint_cost(const MatrixF& seq, const ConstraintTargets& targets, const ConstraintWeights& weights,
                                MatrixF* grad = nullptr);

}  // namespace strider
