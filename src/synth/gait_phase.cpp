#include "synth/gait_phase.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include "core/check.h"

namespace strider {

WaveProjection project_on_waves(const MatrixF& control, const FootstepParams& params, int channel, GaitFrames frames,
                                const GaitPhaseOptions& o, int harmonic) {
  const int n = int(control.rows());
  STRIDER_CHECK(params.size() == n, "one footstep frame per control frame");
  // Prefix sums give each frame's local mean in O(1).
  std::vector<double> prefix(size_t(n) + 1, 0.0);
  for (int t = 0; t < n; ++t) prefix[size_t(t) + 1] = prefix[size_t(t)] + double(control(t, channel));
  const double run_per_frame = o.run_speed / 60.0;
  WaveProjection p;
  double omega = 0;
  for (int t = 0; t < n; ++t) {
    const int a = std::max(0, t - o.mean_half_width), b = std::min(n, t + o.mean_half_width + 1);
    const double x = double(control(t, channel)) - (prefix[size_t(b)] - prefix[size_t(a)]) / double(b - a);
    const double forward = std::abs(double(control(t, 1)));
    const bool read = frames == GaitFrames::all || (frames == GaitFrames::running ? forward >= run_per_frame : forward < run_per_frame);
    if (std::isfinite(x) && read) {
      p.c += x * std::polar(1.0, harmonic * omega);
      p.power += x * x;
      ++p.frames;
    }
    const double step = params.frames[size_t(t)][4];
    if (std::isfinite(step)) omega = std::remainder(omega + step, 2 * M_PI);
  }
  return p;
}

namespace {

double per_frame(const WaveProjection& p) { return p.frames ? std::abs(p.c) / p.frames : 0.0; }

}  // namespace

double sway_phase(const MatrixF& control, const FootstepParams& params, const GaitPhaseOptions& o, double* sway, int* walking_frames,
                  double* coherence) {
  const WaveProjection p = project_on_waves(control, params, 0, GaitFrames::walking, o);
  if (sway) *sway = per_frame(p);
  if (walking_frames) *walking_frames = p.frames;
  if (coherence) *coherence = p.power > 0 ? std::abs(p.c) / std::sqrt(double(p.frames) * p.power) : 0.0;
  return std::arg(p.c);
}

double wobble_phase(const MatrixF& control, const FootstepParams& params, const GaitPhaseOptions& o, double* wobble, int* running_frames) {
  const WaveProjection p = project_on_waves(control, params, 2, GaitFrames::running, o);
  if (wobble) *wobble = per_frame(p);
  if (running_frames) *running_frames = p.frames;
  return std::arg(p.c);
}

GaitPhase gait_phase_from_control(const MatrixF& control, const FootstepParams& params, const GaitPhaseOptions& o) {
  GaitPhase g;
  const double walk = sway_phase(control, params, o, &g.sway, &g.walking_frames, &g.coherence);
  const double run = wobble_phase(control, params, o, &g.wobble, &g.running_frames);
  // A signal that is exactly zero (a script's) says nothing, whatever its floor.
  std::complex<double> start = 0;
  if (g.sway > 0 && g.sway >= o.min_sway && g.coherence >= o.min_coherence) start += std::polar(double(g.walking_frames), o.lag - walk);
  if (g.running_frames >= std::max(1, o.min_run_frames) && g.wobble > 0 && g.wobble >= o.min_wobble)
    start += std::polar(double(g.running_frames), o.run_lag - run);
  if (!(std::abs(start) > 0)) return g;
  g.from_control = true;
  g.phase0 = std::arg(start);
  if (g.phase0 < 0) g.phase0 += 2 * M_PI;
  return g;
}

}  // namespace strider
