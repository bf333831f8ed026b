// The body fit on real capture (issue 16): every clip of the test subjects,
// foot-locked as `view --body` does, fitted with the shipped body. The
// bounds are docs/body.md's figures (mean 0.12 cm, max 1.39 cm over the
// test subjects) plus a stated margin, per clip and over all of them.
#include <gtest/gtest.h>

#include <algorithm>

#include "body/body_model.h"
#include "body/fit.h"
#include "body/sole_contact.h"
#include "motion/contacts.h"
#include "motion/features.h"
#include "motion/foot_lock.h"
#include "synth/dataset.h"
#include "synth/training_run.h"
#include "test_support.h"

namespace strider {

TEST(BodyFit, EveryTestClipOfRealCaptureFitsWithinTheDocumentedError) {
  if (test::cmu_dir().empty()) GTEST_SKIP() << "needs ../shared/mocap/cmu";
  const BodyModel body = read_body_npz(std::filesystem::path(STRIDER_TEST_DIR) / ".." / "smpl" / "strider_neutral.npz");
  DatasetOptions o;
  o.skeleton_for_subject["35"] = "09.asf";
  test::ScratchDir dir;
  const std::vector<DatasetClip> clips = load_clips(test::cmu_subjects_dir(dir, {"09", "35"}), o);
  std::vector<int> test_clips = clips_with_role(clips, Split{}, "test");
  ASSERT_EQ(test_clips.size(), 12u) << "the test subjects 09 and 35 have 12 clips";
  test_clips = test::fewer_when_sanitized(test_clips, 3);
  double weighted = 0, worst = 0;
  long frames = 0;
  for (int id : test_clips) {
    JointMotion m = integrate_features(clips[size_t(id)].features);
    lock_feet(m, detect_contacts(m));
    const BodyFit fit = fit_body(body, m);
    // Per clip: mean within 3 mm (documented 1.2 mm over all), max within 2 cm (documented 1.39 cm).
    EXPECT_LT(fit.mean_error_m, 0.003) << clips[size_t(id)].name;
    EXPECT_LT(fit.max_error_m, 0.02) << clips[size_t(id)].name;
    weighted += fit.mean_error_m * m.frames();
    frames += m.frames();
    worst = std::max(worst, fit.max_error_m);
  }
  // Over all test clips: the documented mean 1.2 mm and max 13.9 mm, plus 25 % and 10 %.
  EXPECT_LT(weighted / double(frames), 0.0015) << "mean over " << frames << " frames";
  EXPECT_LT(worst, 0.0153);
  RecordProperty("mean_error_mm", std::to_string(weighted / double(frames) * 1000));
  RecordProperty("max_error_mm", std::to_string(worst * 1000));
}

// Issue 15 item 5: on every planted frame of every test clip the sole that
// carries the body (a foot flat on the floor, else any planted foot; a foot
// pivoting on its toe pitches its mesh tip below the floor) rests on the
// floor within 5 mm on almost every planted frame, and the body does not bob
// to get there: its root's vertical acceleration stays at the capture hips'. Without the
// placement (soles_on_floor off) the same fits put soles centimetres into
// the floor or above it.
TEST(BodyFit, PlantedSolesRestOnTheFloor) {
  if (test::cmu_dir().empty()) GTEST_SKIP() << "needs ../shared/mocap/cmu";
  const BodyModel body = read_body_npz(std::filesystem::path(STRIDER_TEST_DIR) / ".." / "smpl" / "strider_neutral.npz");
  DatasetOptions o;
  o.skeleton_for_subject["35"] = "09.asf";
  test::ScratchDir dir;
  const std::vector<DatasetClip> clips = load_clips(test::cmu_subjects_dir(dir, {"09", "35"}), o);
  const SoleVertices soles = sole_vertices(body);
  ASSERT_GT(soles.left.size(), 50u);
  ASSERT_GT(soles.right.size(), 50u);
  double worst_on = 0, worst_off = 0, deepest = 0, body_accel = 0, hips_accel = 0;
  long planted = 0, feet = 0, within = 0, carried = 0, steps = 0;
  for (int id : test::fewer_when_sanitized(clips_with_role(clips, Split{}, "test"), 3)) {
    JointMotion m = integrate_features(clips[size_t(id)].features);
    lock_feet(m, detect_contacts(m));
    const auto contacts = detect_contacts(m);
    FitOptions off;
    off.soles_on_floor = false;
    for (bool on : {true, false}) {
      const BodyFit fit = fit_body(body, m, true, nullptr, on ? FitOptions{} : off);
      const BodyShape shape = shape_body(body, fit.betas);
      PosedBody posed;
      for (int t = 0; t < m.frames(); ++t) {
        const auto& c = contacts[size_t(t)];
        bool left = c[0] || c[1], right = c[2] || c[3];
        if (!left && !right) continue;
        const bool left_flat = c[0] && c[1], right_flat = c[2] && c[3];
        if (left_flat != right_flat) left = left_flat, right = right_flat;
        pose_body(body, shape, fit.poses[size_t(t)], posed);
        const std::array<double, 2> low = lowest_sole(posed, soles);
        const double lowest = std::min(left ? low[0] : 1e9, right ? low[1] : 1e9);
        (on ? worst_on : worst_off) = std::max(on ? worst_on : worst_off, std::abs(lowest));
        if (on) {
          ++planted;
          carried += std::abs(lowest) <= 0.005;
          deepest = std::min(deepest, lowest);
          for (int side = 0; side < 2; ++side) {
            if (!(side ? right : left)) continue;
            ++feet;
            within += std::abs(low[size_t(side)]) <= 0.005;
          }
        }
      }
      if (on)
        for (int t = 1; t + 1 < m.frames(); ++t, ++steps) {
          auto y = [&](int f) { return fit.poses[size_t(f)].translation.y(); };
          body_accel += std::abs(y(t + 1) - 2 * y(t) + y(t - 1));
          hips_accel += std::abs(m.at(t + 1, kHips).y - 2 * m.at(t, kHips).y + m.at(t - 1, kHips).y);
        }
    }
  }
  body_accel /= double(steps), hips_accel /= double(steps);
  std::printf(
      "planted frames %ld: carrying sole |y| worst %.2f mm placed, %.1f mm not placed, within 5 mm on %.1f %% of frames; carrying "
      "feet within 5 mm of the floor %.1f %%, deepest %.2f mm; root vertical acceleration %.3f cm/frame^2 (capture hips %.3f)\n",
      planted, worst_on * 1000, worst_off * 1000, 100.0 * double(carried) / double(planted), 100.0 * double(within) / double(feet),
      deepest * 1000, body_accel * 100, hips_accel * 100);
  // Enough planted frames for the shares below to mean something: the 12
  // clips hold over 1,000, the sanitized build's 3 short ones over 100.
  EXPECT_GT(planted, test::kSanitized ? 100 : 1000);
  // Measured: 96.9 % within 5 mm, worst 11.0 mm, root acceleration 0.96x the hips'.
  EXPECT_GT(double(carried) / double(planted), 0.95);
  EXPECT_LT(worst_on, 0.015);
  EXPECT_GT(worst_off, 0.03) << "the placement is what puts them there";
  EXPECT_LT(body_accel, 1.1 * hips_accel) << "the placement makes the body bob";
}

}  // namespace strider
