// Footstep parameters and the square-wave contacts they regenerate (thesis
// §3.3.2 and §3.3.4, eq. 3.9–3.12, after Holden et al. 2016).
//   Γ per frame = (τ_lh, τ_lt, τ_rh, τ_rt, Δω)
//   Δω   phase advance per frame: π over the length of the current half-cycle,
//        i.e. the frames between two contact changes of the left heel,
//        kept between 10 and 60 frames; frames before the first or after the
//        last change take the nearest interval's value
//   τ_j  the share of frames foot joint j is down within ±window frames,
//        clamped to [0.15, 0.85]
//   regeneration: ω_t = ω_0 + Σ_{s<t} Δω_s; joint j is down while
//        sin(ω_t + offset_j) > cos(π τ_j), which holds for exactly a share
//        τ_j of each cycle. Heel offsets 0 (left) and π (right); each toe is
//        shifted `toe_shift` rad from its heel.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "motion/features.h"

namespace strider {

using Contacts = std::vector<std::array<uint8_t, 4>>;  // l_heel, l_toe, r_heel, r_toe per frame

// The contact channels [69:73] of features, as 0/1 per foot joint.
Contacts feature_contacts(const Features& features);
// Writes `contacts` into the channels [69:73] (sizes must match).
void set_feature_contacts(Features& features, const Contacts& contacts);

struct FootstepOptions {
  int min_half_cycle = 10, max_half_cycle = 60;  // frames at 60 fps
  int tau_window = 100;                          // ± frames
  double tau_min = 0.15, tau_max = 0.85;
  double toe_shift = -0.1;                       // rad, toe relative to its heel
};

struct FootstepParams {
  std::vector<std::array<double, 5>> frames;  // τ_lh, τ_lt, τ_rh, τ_rt, Δω
  int size() const { return int(frames.size()); }
};

FootstepParams footstep_params(const Contacts& contacts, const FootstepOptions& options = {});

// Square waves of eq. 3.9 from Γ, starting at phase ω_0.
Contacts square_wave_contacts(const FootstepParams& params, double phase0, const FootstepOptions& options = {});

// The ω_0 (of 128 tried over [0, 2π)) whose waves agree best with `contacts`:
// Γ carries only phase increments, so regeneration is aligned once per clip.
double best_phase(const FootstepParams& params, const Contacts& contacts, const FootstepOptions& options = {});

// The square waves of a clip's own Γ, phase aligned to its detected contacts:
// what the synthesis pipeline feeds the ControlMapper, so training sees the
// same kind of contacts.
Contacts regenerated_contacts(const Features& features, const FootstepOptions& options = {});

// Share of foot-joint frames on which two contact sequences agree.
double contact_agreement(const Contacts& a, const Contacts& b);

}  // namespace strider
