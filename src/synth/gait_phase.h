// Where in the gait cycle a control starts: the ω_0 of footsteps.h's square
// waves. FootstepNet's Γ carries only phase increments, so its waves start
// at an arbitrary ω_0 (0 before this), and a replayed capture's feet came
// down half a cycle from the capture's as often as not. A captured gait's
// control says where the cycle is, once per stride (docs/footsteps.md):
// walking, the root sways toward the stance foot; running, it sways too
// little and too irregularly to say (the statistic scatters over the circle
// on the training runs), but the facing wobbles with the pelvis, so the yaw
// rate oscillates at the waves' rate. Each, less its local mean, is
// projected on the waves' own phase over the frames of its gait:
//   Ω_t = Σ_{s<t} Δω_s          the waves' phase from ω_0 = 0
//   c_walk = Σ v̂_t e^{iΩ_t}     sideways m/frame, frames with |forward| < run_speed
//   c_run  = Σ ŷ_t e^{iΩ_t}     yaw rad/frame, frames with |forward| ≥ run_speed
//   each says ω_0 = lag − arg c when |c| / its frames passes its floor
//   (and, for c_walk, coherence ≥ min_coherence); both: their circular mean
//   weighted by frames; neither: ω_0 = 0
//   coherence = |c| / √(frames · Σ v̂²)   (1/√2 for a pure sway at the
//                                waves' rate; low for a scripted sidestep's ramps)
// Only a replayed capture's control carries its gait: synthesis reads it
// when told the control is one (SynthesisOptions::phase_from_control).
// Each lag is the circular mean of ω_0* + arg c over the training clips of
// its gait, ω_0* the start that best aligns a clip's waves to its detected
// contacts (`strider-bench footsteps --net` measures them).
#pragma once
#include <complex>

#include "nn/tensor.h"
#include "synth/footsteps.h"

namespace strider {

using MatrixF = nn::Matrix<float>;

struct GaitPhaseOptions {
  double lag = -0.05;         // rad, walks' sway, measured on the training walks (strider-bench footsteps)
  double run_lag = -1.04;     // rad, runs' yaw wobble, measured on the training runs
  double run_speed = 1.9;     // m/s: slower frames are read for sway, faster ones for the wobble
  double min_sway = 1e-4;     // m/frame of sideways sway at the waves' rate (chosen on the training clips)
  double min_wobble = 1e-4;   // rad/frame of yaw wobble at the waves' rate (chosen on the training clips)
  int min_run_frames = 40;    // running frames before their wobble is read (about a stride; chosen on the training clips)
  double min_coherence = 0;   // share of the sway at the waves' rate; any floor lost agreement on the training clips
  int mean_half_width = 30;   // frames of the local mean taken off each signal
};

// control: (N, 3) sideways m/frame, forward m/frame, yaw rad/frame at 60 fps;
// params: FootstepNet's Γ for it (N frames).
struct GaitPhase {
  double phase0 = 0;  // ω_0 for square_wave_contacts
  double sway = 0;    // |c_walk| / walking frames, m/frame
  double coherence = 0;
  int walking_frames = 0;
  double wobble = 0;  // |c_run| / running frames, rad/frame
  int running_frames = 0;
  bool from_control = false;  // false: neither signal passed its floor, ω_0 = 0
};
GaitPhase gait_phase_from_control(const MatrixF& control, const FootstepParams& params, const GaitPhaseOptions& options = {});

// Which frames a projection reads: slower than run_speed, not slower, or all.
enum class GaitFrames { walking, running, all };

// One control channel less its ±mean_half_width local mean, projected on the
// k-th harmonic of the waves' phase over the chosen frames:
//   c = Σ x̂_t e^{ikΩ_t},  power = Σ x̂_t²  (non-finite x̂_t are skipped)
// c_walk is (channel 0, walking, k = 1), c_run (channel 2, running, k = 1).
struct WaveProjection {
  std::complex<double> c = 0;
  double power = 0;
  int frames = 0;
};
WaveProjection project_on_waves(const MatrixF& control, const FootstepParams& params, int channel, GaitFrames frames,
                                const GaitPhaseOptions& options, int harmonic = 1);

// arg c_walk and arg c_run alone (no lag, no floor), for measuring the lags.
double sway_phase(const MatrixF& control, const FootstepParams& params, const GaitPhaseOptions& options, double* sway = nullptr,
                  int* walking_frames = nullptr, double* coherence = nullptr);
double wobble_phase(const MatrixF& control, const FootstepParams& params, const GaitPhaseOptions& options, double* wobble = nullptr,
                    int* running_frames = nullptr);

}  // namespace strider
