#include "synth/gait_phase.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include "core/check.h"

namespace strider {

double sway_phase(const MatrixF& control, const FootstepParams& params, const GaitPhaseOptions& o, double* sway, int* walking_frames,
                  double* coherence) {
  const int n = int(control.rows());
  STRIDER_CHECK(params.size() == n, "one footstep frame per control frame");
  // Prefix sums give each frame's local mean sideways velocity in O(1).
  std::vector<double> prefix(size_t(n) + 1, 0.0);
  for (int t = 0; t < n; ++t) prefix[size_t(t) + 1] = prefix[size_t(t)] + double(control(t, 0));
  const double run_per_frame = o.run_speed / 60.0;
  std::complex<double> c = 0;
  double omega = 0, power = 0;
  int walking = 0;
  for (int t = 0; t < n; ++t) {
    const int a = std::max(0, t - o.mean_half_width), b = std::min(n, t + o.mean_half_width + 1);
    const double v = double(control(t, 0)) - (prefix[size_t(b)] - prefix[size_t(a)]) / double(b - a);
    if (std::isfinite(v) && std::abs(double(control(t, 1))) < run_per_frame) {
      c += v * std::polar(1.0, omega);
      power += v * v;
      ++walking;
    }
    const double step = params.frames[size_t(t)][4];
    if (std::isfinite(step)) omega = std::remainder(omega + step, 2 * M_PI);
  }
  if (sway) *sway = walking ? std::abs(c) / walking : 0.0;
  if (walking_frames) *walking_frames = walking;
  if (coherence) *coherence = power > 0 ? std::abs(c) / std::sqrt(double(walking) * power) : 0.0;
  return std::arg(c);
}

GaitPhase gait_phase_from_control(const MatrixF& control, const FootstepParams& params, const GaitPhaseOptions& o) {
  GaitPhase g;
  const double alpha = sway_phase(control, params, o, &g.sway, &g.walking_frames, &g.coherence);
  if (!(g.sway >= o.min_sway) || !(g.coherence >= o.min_coherence)) return g;
  g.from_control = true;
  g.phase0 = std::remainder(o.lag - alpha, 2 * M_PI);
  if (g.phase0 < 0) g.phase0 += 2 * M_PI;
  return g;
}

}  // namespace strider
