// The body fit on real capture (issue 16): every clip of the test subjects,
// foot-locked as `view --body` does, fitted with the shipped body. The
// bounds are docs/body.md's figures (mean 0.12 cm, max 1.39 cm over the
// test subjects) plus a stated margin, per clip and over all of them.
#include <gtest/gtest.h>

#include <algorithm>

#include "body/body_model.h"
#include "body/fit.h"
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

}  // namespace strider
