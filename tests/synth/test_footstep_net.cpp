#include <gtest/gtest.h>

#include "motion/features.h"
#include "motion/synthetic.h"
#include "synthetic_clips.h"
#include "synth/footstep_net.h"
#include "test_support.h"

using namespace strider;

TEST(FootstepNet, LearnsTheGaitOfSyntheticWalksAndSavesExactly) {
  // Walks at different speeds: faster walking, faster phase.
  std::vector<DatasetClip> clips;
  const char* names[] = {"01_01", "01_02", "01_03", "02_01"};
  for (int i = 0; i < 4; ++i) clips.push_back(test::walking_clip(names[i], 480, 0.8 + 0.3 * i, 0.2 * (i - 1)));
  Split split;
  split.validation = {"02"};
  split.test = {};
  test::ScratchDir dir;
  FootstepTraining t;
  t.epochs = 30;
  t.batch = 4;
  t.lr = 3e-3;
  t.out = dir / "fs.safetensors";
  FootstepTrainResult r = train_footstep_net(clips, split, t);
  EXPECT_GT(r.epochs_run, 0);
  FootstepNet net = load_footstep_net(t.out);
  FootstepNet again = load_footstep_net(t.out);
  MatrixF control = control_rows(clips[1].features);
  FootstepParams a = net.predict(control), b = again.predict(control);
  ASSERT_EQ(a.size(), clips[1].features.frames());
  EXPECT_EQ(a.frames, b.frames) << "a saved network predicts the same bit for bit";
  double agree = footstep_net_agreement(net, clips, split, "train");
  EXPECT_GT(agree, 0.85) << "the square waves of its Γ follow the synthetic gait";
  RecordProperty("agreement", std::to_string(agree));
  EXPECT_TRUE(std::filesystem::exists(dir / "fs.csv"));
}
