#include "synth/footsteps.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "core/error.h"

namespace strider {

Contacts feature_contacts(const Features& f) {
  Contacts c(static_cast<size_t>(f.frames()));
  for (int t = 0; t < f.frames(); ++t)
    for (int j = 0; j < 4; ++j) c[size_t(t)][size_t(j)] = f.row(t)[kFeatContacts + j] > 0.5;
  return c;
}

void set_feature_contacts(Features& f, const Contacts& c) {
  STRIDER_CHECK(int(c.size()) == f.frames(), "one contact frame per feature frame");
  for (int t = 0; t < f.frames(); ++t)
    for (int j = 0; j < 4; ++j) f.row(t)[kFeatContacts + j] = c[size_t(t)][size_t(j)];
}

Contacts regenerated_contacts(const Features& f, const FootstepOptions& o) {
  Contacts detected = feature_contacts(f);
  FootstepParams p = footstep_params(detected, o);
  return square_wave_contacts(p, best_phase(p, detected, o), o);
}

FootstepParams footstep_params(const Contacts& c, const FootstepOptions& o) {
  const int n = int(c.size());
  FootstepParams p;
  p.frames.resize(size_t(n));
  // Δω from the left heel's contact changes.
  std::vector<int> changes;
  for (int t = 1; t < n; ++t)
    if (c[size_t(t)][0] != c[size_t(t - 1)][0]) changes.push_back(t);
  auto omega = [&](int frames) { return kPi / std::clamp(frames, o.min_half_cycle, o.max_half_cycle); };
  for (int t = 0; t < n; ++t) {
    double d = 0;
    if (changes.size() >= 2) {
      auto it = std::upper_bound(changes.begin(), changes.end(), t);
      size_t k = size_t(it - changes.begin());  // changes[k-1] <= t < changes[k]
      if (k == 0) k = 1;
      if (k >= changes.size()) k = changes.size() - 1;
      d = omega(changes[k] - changes[k - 1]);
    } else if (changes.size() == 1) {
      d = omega(o.max_half_cycle);  // one step only: the slowest gait
    }
    p.frames[size_t(t)][4] = d;
  }
  // τ: share of down frames in a ±window, by prefix sums.
  for (int j = 0; j < 4; ++j) {
    std::vector<int> sum(size_t(n) + 1, 0);
    for (int t = 0; t < n; ++t) sum[size_t(t) + 1] = sum[size_t(t)] + c[size_t(t)][size_t(j)];
    for (int t = 0; t < n; ++t) {
      int a = std::max(0, t - o.tau_window), b = std::min(n, t + o.tau_window + 1);
      double tau = double(sum[size_t(b)] - sum[size_t(a)]) / double(b - a);
      p.frames[size_t(t)][size_t(j)] = std::clamp(tau, o.tau_min, o.tau_max);
    }
  }
  return p;
}

Contacts square_wave_contacts(const FootstepParams& p, double phase0, const FootstepOptions& o) {
  const double offsets[4] = {0, o.toe_shift, kPi, kPi + o.toe_shift};
  Contacts out(size_t(p.size()));
  double phase = phase0;
  for (int t = 0; t < p.size(); ++t) {
    for (int j = 0; j < 4; ++j)
      out[size_t(t)][size_t(j)] = std::sin(phase + offsets[j]) > std::cos(kPi * p.frames[size_t(t)][size_t(j)]);
    phase += p.frames[size_t(t)][4];
  }
  return out;
}

double contact_agreement(const Contacts& a, const Contacts& b) {
  size_t n = std::min(a.size(), b.size()), same = 0;
  for (size_t t = 0; t < n; ++t)
    for (size_t j = 0; j < 4; ++j) same += a[t][j] == b[t][j];
  return n ? double(same) / double(4 * n) : 1.0;
}

double best_phase(const FootstepParams& p, const Contacts& c, const FootstepOptions& o) {
  double best = 0, best_score = -1;
  for (int k = 0; k < 128; ++k) {
    double phase = 2 * kPi * k / 128;
    double score = contact_agreement(square_wave_contacts(p, phase, o), c);
    if (score > best_score) best_score = score, best = phase;
  }
  return best;
}

}  // namespace strider
