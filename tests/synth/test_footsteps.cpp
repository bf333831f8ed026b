#include <gtest/gtest.h>

#include <cmath>

#include "synth/footsteps.h"

using namespace strider;

namespace {
// Alternating gait: each heel down for `down` of every `period` frames, the
// right half a period later, toes a few frames after their heels.
Contacts gait(int frames, int period, int down, int toe_lag) {
  Contacts c(static_cast<size_t>(frames));
  for (int t = 0; t < frames; ++t) {
    auto on = [&](int shift) { return ((t - shift) % period + period) % period < down; };
    c[size_t(t)] = {uint8_t(on(0)), uint8_t(on(toe_lag)), uint8_t(on(period / 2)), uint8_t(on(period / 2 + toe_lag))};
  }
  return c;
}
}  // namespace

TEST(Footsteps, ParametersOfARegularGait) {
  Contacts c = gait(600, 60, 36, 3);  // 1 s cycle, 60 % down
  FootstepParams p = footstep_params(c);
  ASSERT_EQ(p.size(), 600);
  // The left heel changes every 36 and 24 frames: Δω alternates between π/36 and π/24.
  EXPECT_NEAR(p.frames[300][4], 3.14159265358979 / 36, 1e-9);
  EXPECT_NEAR(p.frames[340][4], 3.14159265358979 / 24, 1e-9);
  EXPECT_NEAR(p.frames[300][0], 0.6, 0.02) << "τ is the share of down frames";
  Contacts still(100, {1, 1, 1, 1});
  FootstepParams ps = footstep_params(still);
  EXPECT_DOUBLE_EQ(ps.frames[50][4], 0) << "standing: the phase does not advance";
  EXPECT_DOUBLE_EQ(ps.frames[50][0], 0.85) << "τ clamped";
}

TEST(Footsteps, SquareWavesRegenerateTheContacts) {
  for (int period : {40, 60, 90}) {
    Contacts c = gait(900, period, period / 2, 0);
    FootstepOptions o;
    o.toe_shift = 0;
    FootstepParams p = footstep_params(c, o);
    Contacts r = square_wave_contacts(p, best_phase(p, c, o), o);
    EXPECT_GT(contact_agreement(r, c), 0.95) << "period " << period;
  }
}

TEST(Footsteps, TauSetsTheDutyCycleOfTheWave) {
  FootstepParams p;
  p.frames.assign(1200, {0.3, 0.3, 0.6, 0.6, 2 * 3.14159265358979 / 60});
  Contacts r = square_wave_contacts(p, 0.0);
  double left = 0, right = 0;
  for (auto& f : r) left += f[0], right += f[2];
  EXPECT_NEAR(left / 1200, 0.3, 0.02);
  EXPECT_NEAR(right / 1200, 0.6, 0.02);
  EXPECT_DOUBLE_EQ(contact_agreement(r, r), 1.0);
}
