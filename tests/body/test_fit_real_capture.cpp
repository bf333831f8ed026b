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
  const std::vector<DatasetClip> clips = load_clips(test::cmu_dir(), o);
  const std::vector<int> test_clips = clips_with_role(clips, Split{}, "test");
  ASSERT_EQ(test_clips.size(), 12u) << "the test subjects 09 and 35 have 12 clips";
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

// Issue 15 item 5: on every planted frame of every test clip the lowest
// planted sole, not a joint, rests on the floor, and no planted foot goes
// into it. Without the placement (soles_on_floor off) the same fits put soles
// centimetres into the floor or above it. With both feet planted, the second
// may still be lifting off: the detector calls a heel planted up to 12 cm up.
TEST(BodyFit, PlantedSolesRestOnTheFloor) {
  if (test::cmu_dir().empty()) GTEST_SKIP() << "needs ../shared/mocap/cmu";
  const BodyModel body = read_body_npz(std::filesystem::path(STRIDER_TEST_DIR) / ".." / "smpl" / "strider_neutral.npz");
  DatasetOptions o;
  o.skeleton_for_subject["35"] = "09.asf";
  const std::vector<DatasetClip> clips = load_clips(test::cmu_dir(), o);
  const SoleVertices soles = sole_vertices(body);
  ASSERT_GT(soles.left.size(), 50u);
  ASSERT_GT(soles.right.size(), 50u);
  double worst_on = 0, worst_off = 0, deepest = 0;
  long planted = 0, feet = 0, within = 0;
  for (int id : clips_with_role(clips, Split{}, "test")) {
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
        const bool left = c[0] || c[1], right = c[2] || c[3];
        if (!left && !right) continue;
        pose_body(body, shape, fit.poses[size_t(t)], posed);
        const std::array<double, 2> low = lowest_sole(posed, soles);
        const double lowest = std::min(left ? low[0] : 1e9, right ? low[1] : 1e9);
        (on ? worst_on : worst_off) = std::max(on ? worst_on : worst_off, std::abs(lowest));
        if (on) {
          ++planted;
          for (int side = 0; side < 2; ++side) {
            if (!(side ? right : left)) continue;
            deepest = std::min(deepest, low[size_t(side)]);
            ++feet;
            within += std::abs(low[size_t(side)]) <= 0.005;
          }
        }
      }
    }
  }
  std::printf(
      "planted frames %ld: lowest planted sole |y| worst %.2f mm placed, %.1f mm not placed; planted feet within 5 mm of the "
      "floor %.1f %%, deepest %.2f mm\n",
      planted, worst_on * 1000, worst_off * 1000, 100.0 * double(within) / double(feet), deepest * 1000);
  EXPECT_GT(planted, 1000);
  EXPECT_LT(worst_on, 1e-6);
  EXPECT_GT(deepest, -1e-6) << "no planted foot goes into the floor";
  EXPECT_GT(worst_off, 0.01) << "the placement is what puts them there";
}

}  // namespace strider
