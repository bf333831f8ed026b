// Where in the gait cycle a control starts: the ω_0 of footsteps.h's square
// waves. FootstepNet's Γ carries only phase increments, so its waves start
// at an arbitrary ω_0 (0 before this), and a replayed capture's feet came
// down half a cycle from the capture's as often as not. A captured walk's
// control says where the cycle is: the root sways toward the stance foot once
// per stride, so its sideways velocity, less its local mean, oscillates at the
// waves' own rate with a fixed lag behind them (docs/footsteps.md):
//   Ω_t = Σ_{s<t} Δω_s          the waves' phase from ω_0 = 0
//   c   = Σ_t v̂_t e^{iΩ_t}      over walking frames (|forward| < run_speed)
//   ω_0 = lag − arg c            when |c| / walking frames ≥ min_sway (and the
//                                coherence ≥ min_coherence), else 0
//   coherence = |c| / √(walking frames · Σ v̂²)   (1/√2 for a pure sway at the
//                                waves' rate; low for a scripted sidestep's ramps)
// Only a replayed capture's control carries its gait: synthesis reads it
// when told the control is one (SynthesisOptions::phase_from_control).
// `lag` is the circular mean of ω_0* + arg c over the training walks, ω_0*
// the start that best aligns each clip's waves to its detected contacts
// (`strider-bench footsteps` measures it). Runs sway too little and too
// irregularly to say (the same statistic scatters over the circle).
#pragma once
#include "nn/tensor.h"
#include "synth/footsteps.h"

namespace strider {

using MatrixF = nn::Matrix<float>;

struct GaitPhaseOptions {
  double lag = -0.05;         // rad, measured on the training walks (strider-bench footsteps)
  double run_speed = 1.9;     // m/s; faster frames say nothing
  double min_sway = 1e-4;     // m/frame of sideways sway at the waves' rate (chosen on the training clips)
  double min_coherence = 0;   // share of the sway at the waves' rate; any floor lost agreement on the training clips
  int mean_half_width = 30;   // frames of the local mean taken off the sideways velocity
};

// control: (N, 3) sideways m/frame, forward m/frame, yaw rad/frame at 60 fps;
// params: FootstepNet's Γ for it (N frames).
struct GaitPhase {
  double phase0 = 0;  // ω_0 for square_wave_contacts
  double sway = 0;    // |c| / walking frames, m/frame
  double coherence = 0;
  int walking_frames = 0;
  bool from_control = false;  // false: too little sway, ω_0 = 0
};
GaitPhase gait_phase_from_control(const MatrixF& control, const FootstepParams& params, const GaitPhaseOptions& options = {});

// arg c alone (no lag, no threshold), for measuring `lag`.
double sway_phase(const MatrixF& control, const FootstepParams& params, const GaitPhaseOptions& options, double* sway = nullptr,
                  int* walking_frames = nullptr, double* coherence = nullptr);

}  // namespace strider
