// Integration tests over the real CMU data in ../shared/mocap/cmu. They skip,
// saying so, where the shared data is not beside the checkout.
#include <gtest/gtest.h>

#include "motion/features.h"
#include "motion/load.h"
#include "test_support.h"

using namespace strider;

TEST(CmuIntegration, IntegratedFeaturesReproduceEveryAsfAmcClip) {
  auto cmu = test::cmu_dir();
  if (cmu.empty()) GTEST_SKIP() << "../shared/mocap/cmu not found: skipping the real-data test";
  int clips = 0;
  double worst = 0;
  std::string worst_clip;
  for (auto& entry : std::filesystem::directory_iterator(cmu / "asfamc")) {
    if (entry.path().extension() != ".amc") continue;
    LoadOptions o;
    if (entry.path().stem().string().rfind("35_", 0) == 0) o.skeleton = (cmu / "asfamc" / "09.asf").string();
    JointMotion m = load_motion(entry.path(), o);
    ASSERT_GT(m.frames(), 10) << entry.path();
    Features f = compute_features(m);
    JointMotion w = integrate_features(f);
    for (size_t i = 0; i < m.positions.size(); ++i) {
      double d = glm::length(w.positions[i] - m.positions[i]);
      if (d > worst) {
        worst = d;
        worst_clip = entry.path().filename().string();
      }
    }
    ++clips;
  }
  EXPECT_GE(clips, 100);
  EXPECT_LT(worst, 0.01) << "worst clip " << worst_clip;
  std::printf("[ info ] %d CMU clips, worst integration error %.3g m (%s)\n", clips, worst, worst_clip.c_str());
}

TEST(CmuIntegration, ClipsLookHuman) {
  auto cmu = test::cmu_dir();
  if (cmu.empty()) GTEST_SKIP() << "../shared/mocap/cmu not found";
  // 16_15 is a walk: about 1 m/s forward, hips near 0.95 m, feet down ~60% of the time.
  JointMotion m = load_motion(cmu / "asfamc" / "16_15.amc");
  EXPECT_EQ(m.fps, 60);
  EXPECT_NEAR(m.frames(), 236, 1);  // 471 frames at 120 fps
  Features f = compute_features(m);
  double vz = 0, contact = 0;
  for (int t = 0; t < f.frames(); ++t) {
    vz += f.row(t)[kFeatVelZ] * 60;
    contact += f.row(t)[kFeatContacts];
  }
  EXPECT_NEAR(vz / f.frames(), 1.1, 0.3);
  EXPECT_NEAR(m.at(0, kHips).y, 0.95, 0.1);
  EXPECT_NEAR(contact / f.frames(), 0.6, 0.15);
}

TEST(CmuIntegration, ReadsTheIcloneBvh) {
  auto cmu = test::cmu_dir();
  if (cmu.empty()) GTEST_SKIP() << "../shared/mocap/cmu not found";
  LoadedClip lc = load_clip(cmu / "iclone" / "01_01.bvh");
  EXPECT_EQ(lc.rig.name, "iclone_cc_base");
  EXPECT_EQ(lc.clip.fps, 60);
  JointMotion m = load_motion(cmu / "iclone" / "01_01.bvh");
  EXPECT_NEAR(m.at(0, kHead).y - m.at(0, kLAnkle).y, 1.5, 0.2) << "units were not guessed as centimetres";
}
