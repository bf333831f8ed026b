// Constrained synthesis (synth/constraints.h, the refinement in
// synth/synthesize.h): every cost's gradient against central finite
// differences, each cost zero where it should be, and the refinement of the
// shipped TransformerAE pipeline making the body follow its root and plant
// its feet on a control script.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "motion/synthetic.h"
#include "synth/constraints.h"
#include "synth/synthesis_eval.h"
#include "synth/synthesize.h"

using namespace strider;

namespace {

// A synthetic walk's features with some noise, feet pushed below the floor
// in places, and contacts on for stretches, so every term is active.
struct Case {
  MatrixF seq;
  ConstraintTargets targets;
};

Case make_case(int n) {
  Features f = compute_features(test::walking_motion(n, 1.3, 0.4));
  Case c;
  c.seq.resize(n, kFeatures);
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.f, 0.01f);
  for (int t = 0; t < n; ++t)
    for (int k = 0; k < kFeatures; ++k) c.seq(t, k) = float(f.row(t)[k]) + (k >= 3 && k < 66 ? noise(rng) : 0.f);
  for (int t = 0; t < n; t += 5) c.seq(t, 3 + 3 * kLToe + 1) = -0.02f;  // below the floor
  MatrixF control(n, 3);
  Contacts contacts{size_t(n)};
  for (int t = 0; t < n; ++t) {
    for (int k = 0; k < 3; ++k) control(t, k) = float(f.row(t)[kFeatVelX + k]) * 1.1f;
    for (int i = 0; i < 4; ++i) contacts[size_t(t)][size_t(i)] = ((t / 15 + i) % 2) == 0;
  }
  c.targets = constraint_targets(control, contacts, {0.01f, 0.02f, 0.01f});
  c.targets.bone_cm = median_bone_lengths(c.seq);
  for (double& l : c.targets.bone_cm) l *= 1.05;
  return c;
}

}  // namespace

TEST(Constraints, GradientMatchesFiniteDifferences) {
  Case c = make_case(50);
  ConstraintWeights w;
  w.skate = 1.3, w.ground = 0.7, w.lift = 0.8, w.clearance = 0.6, w.hips = 1.1, w.hips_velocity = 30, w.facing = 90, w.root = 0.9,
  w.bones = 1.2;
  MatrixF grad;
  constraint_cost(c.seq, c.targets, w, &grad);
  double worst = 0;
  int checked = 0;
  // Every joint coordinate of a few frames and the root channels of all.
  for (int t : {0, 1, 7, 24, 25, 49})
    for (int k = 3; k < 69; ++k) {
      const float h = k < 66 ? 2e-4f : 2e-5f;
      MatrixF a = c.seq, b = c.seq;
      a(t, k) += h;
      b(t, k) -= h;
      double fd =
          (constraint_cost(a, c.targets, w).total(w) - constraint_cost(b, c.targets, w).total(w)) / (double(a(t, k)) - double(b(t, k)));
      double an = grad(t, k);
      double err = std::abs(fd - an) / std::max(1e-2, std::abs(fd) + std::abs(an));
      worst = std::max(worst, err);
      ++checked;
      EXPECT_LT(err, 2e-2) << "frame " << t << " channel " << k << ": analytic " << an << ", finite differences " << fd;
    }
  EXPECT_GT(checked, 300);
}

TEST(Constraints, EachTermVanishesOnMotionThatMeetsIt) {
  // A pose standing still on the spot, hips over the root, feet on the floor,
  // the request standing still too: skate, ground, hips, facing, root and
  // bones are all zero.
  const int n = 40;
  auto pose = test::standing_pose();
  MatrixF seq = MatrixF::Zero(n, kFeatures);
  for (int t = 0; t < n; ++t)
    for (int j = 0; j < kJoints; ++j)
      for (int k = 0; k < 3; ++k) seq(t, 3 + 3 * j + k) = float(pose[size_t(j)][k]);
  Contacts contacts(size_t(n), {1, 1, 1, 1});
  ConstraintTargets tg = constraint_targets(MatrixF::Zero(n, 3), contacts, {1, 1, 1});
  tg.bone_cm = median_bone_lengths(seq);
  ConstraintTerms z = constraint_cost(seq, tg, {});
  EXPECT_LT(z.skate, 1e-9);
  EXPECT_LT(z.ground, 1e-9);
  EXPECT_LT(z.lift, 1e-9);
  EXPECT_LT(z.clearance, 1e-9);
  EXPECT_LT(z.hips, 1e-9);
  EXPECT_LT(z.facing, 1e-9);
  EXPECT_LT(z.root, 1e-9);
  EXPECT_LT(z.bones, 1e-6);
  // Now the request walks at 1 m/s and turns: the planted feet move in the
  // world with the root (skate), the decoder's root channels disagree.
  MatrixF walk(n, 3);
  for (int t = 0; t < n; ++t) walk(t, 0) = 0, walk(t, 1) = 1.f / 60, walk(t, 2) = 0.01f;
  ConstraintTargets moving = constraint_targets(walk, contacts, {1, 1, 1});
  moving.bone_cm = tg.bone_cm;
  ConstraintTerms m = constraint_cost(seq, moving, {});
  EXPECT_NEAR(std::sqrt(m.skate), 100.0 / 60, 0.3);  // ≈ the root's 1.67 cm per frame
  EXPECT_GT(m.root, 0);
  // Lifted 10 cm while the square waves say contact: every foot joint
  // hovers above the height a planted heel and toe may have.
  MatrixF lifted = seq;
  for (int t = 0; t < n; ++t)
    for (int j = 0; j < kJoints; ++j) lifted(t, 4 + 3 * j) += 0.10f;
  ConstraintTerms l = constraint_cost(lifted, tg, {});
  const double heel = test::standing_pose()[kLAnkle].y * 100 + 10 - kPlantedFootCm[0],
               toe = test::standing_pose()[kLToe].y * 100 + 10 - kPlantedFootCm[1];
  EXPECT_NEAR(l.lift, 0.5 * (heel * heel + toe * toe), 1.0);
  EXPECT_LT(l.ground, 1e-9);
  // The square waves have every foot in the air while it stands on the
  // floor: each heel and toe below the clearance height costs its shortfall.
  ConstraintTargets swinging = constraint_targets(MatrixF::Zero(n, 3), Contacts(size_t(n), {0, 0, 0, 0}), {1, 1, 1});
  swinging.bone_cm = tg.bone_cm;
  ConstraintTerms a = constraint_cost(seq, swinging, {});
  auto shortfall = [](int j) { return std::max(0.0, kSwingClearanceCm - test::standing_pose()[size_t(j)].y * 100); };
  const double sl = shortfall(kLAnkle), st = shortfall(kLToe);
  EXPECT_GT(st, 0);
  EXPECT_NEAR(a.clearance, 0.5 * (sl * sl + st * st), 1e-3);
  EXPECT_LT(constraint_cost(lifted, swinging, {}).clearance, 1e-9) << "10 cm up, the feet clear the floor";
}

TEST(Constraints, RefinementMakesTheShippedBodyFollowItsRoot) {
  std::error_code ec;
  if (!std::filesystem::exists(test::repository_root() / "models" / "tae_mapper.safetensors", ec)) GTEST_SKIP() << "no shipped weights";
  Pipeline p = load_pipeline(test::repository_root() / "models" / "tae_mapper.safetensors", test::repository_root() / "models" / "footsteps.safetensors");
  // 10 s: walk, turn left, speed up, sidestep.
  const int n = 600;
  MatrixF control(n, 3);
  for (int t = 0; t < n; ++t) {
    double s = t / 60.0;
    control(t, 0) = float(s > 7.5 ? 0.4 / 60 : 0.0);
    control(t, 1) = float((s < 4 ? 1.2 : s < 7.5 ? 2.0 : 0.3) / 60);
    control(t, 2) = float(s > 2 && s < 4 ? 60.0 / 60 * 3.14159265 / 180 : 0.0);
  }
  SynthesisOptions raw;
  raw.constrain.enabled = false;
  SynthesisOptions refined;
  Synthesis a = synthesize(p, control, raw), b = synthesize(p, control, refined);
  ASSERT_EQ(b.features.frames(), n);
  EXPECT_LT(b.after.total(refined.constrain.weights), 0.5 * b.before.total(refined.constrain.weights));
  ControlFollowing fa = control_following(a.features, control), fb = control_following(b.features, control);
  // The hips-derived root follows the request: sideways and forward RMSE at
  // most half the raw pipeline's, and within issue 12's 8 cm/s (measured
  // 21.9 → 4.3 and 20.0 → 1.9 with the hips jitter filter and facing at
  // 10,000; 10.7 and 9.2 before either).
  EXPECT_LT(fb.sideways_cm_s, 0.5 * fa.sideways_cm_s + 1e-9) << fa.sideways_cm_s << " → " << fb.sideways_cm_s;
  EXPECT_LT(fb.forward_cm_s, 0.5 * fa.forward_cm_s + 1e-9) << fa.forward_cm_s << " → " << fb.forward_cm_s;
  EXPECT_LT(fb.sideways_cm_s, 8.0);
  EXPECT_LT(fb.forward_cm_s, 8.0);
  // Planted feet stay put: the world speed of heels and toes while the
  // square waves hold them in contact falls (the skate term itself is not
  // comparable before and after, as lowered feet join its below-5-cm set),
  // and the feet are not lifted far out of the measure to get there
  // (measured with the shipped weights, lift and clearance at 2: 0.76 →
  // 0.29 m/s, 32 % → 38 % of foot frames below 5 cm).
  auto planted_speed = [&](const Synthesis& s, double* down) {
    JointMotion w = integrate_features(s.features);
    double sum = 0;
    long pairs = 0, low = 0, all = 0;
    for (int t = 0; t + 1 < n; ++t)
      for (int i = 0; i < 4; ++i) {
        const int j = kFootJoints[size_t(i)];
        low += w.at(t, j).y < 0.05;
        ++all;
        if (!s.contacts[size_t(t)][size_t(i)] || !s.contacts[size_t(t) + 1][size_t(i)]) continue;
        Vec3 d = w.at(t + 1, j) - w.at(t, j);
        sum += std::hypot(d.x, d.z) * 60;
        ++pairs;
      }
    *down = double(low) / double(all);
    return sum / double(pairs);
  };
  double down_a = 0, down_b = 0;
  const double va = planted_speed(a, &down_a), vb = planted_speed(b, &down_b);
  EXPECT_LT(vb, 0.5 * va) << va << " → " << vb << " m/s";
  EXPECT_GT(down_b, down_a - 0.05) << "feet below 5 cm: " << down_a << " → " << down_b;
  // Same input, same output.
  Synthesis again = synthesize(p, control, refined);
  EXPECT_EQ(again.features.values, b.features.values);
}

TEST(Constraints, WeightsAreSetByTermName) {
  ConstraintWeights w;
  EXPECT_TRUE(set_constraint_weight(w, "lift=2.5"));
  EXPECT_EQ(w.lift, 2.5);
  EXPECT_TRUE(set_constraint_weight(w, "hips_velocity=0"));
  EXPECT_EQ(w.hips_velocity, 0);
  for (const char* bad : {"lfit=2", "skate=-1", "skate=abc", "skate=", "skate", "=3", "skate=nan", "skate=1e400"})
    EXPECT_FALSE(set_constraint_weight(w, bad)) << bad;
  EXPECT_EQ(w.skate, ConstraintWeights{}.skate) << "a rejected assignment changes nothing";
  // Every term in the table reaches its own weight.
  for (const ConstraintTermInfo& t : kConstraintTerms) {
    ConstraintWeights x;
    ASSERT_TRUE(set_constraint_weight(x, std::string(t.name) + "=123"));
    EXPECT_EQ(x.*t.weight, 123) << t.name;
    int changed = 0;
    for (const ConstraintTermInfo& u : kConstraintTerms) changed += x.*u.weight == 123;
    EXPECT_EQ(changed, 1) << t.name;
  }
}
