// Motion matching: replaying a database clip's own control and contacts
// finds that clip again; the root follows the request; transitions are smooth.
#include <gtest/gtest.h>

#include "motion/features.h"
#include "motion/synthetic.h"
#include "synthetic_clips.h"
#include "synth/footstep_net.h"
#include "synth/metrics.h"
#include "synth/motion_matching.h"

using namespace strider;

namespace {
std::vector<DatasetClip> walks() {
  std::vector<DatasetClip> clips;
  for (int i = 0; i < 4; ++i) clips.push_back(test::walking_clip("01_0" + std::to_string(i + 1), 400, 0.7 + 0.4 * i, 0.25 * (i - 1.5)));
  return clips;
}
}  // namespace

TEST(MotionMatching, FindsTheClipWhoseControlItIsGiven) {
  std::vector<DatasetClip> clips = walks();
  MotionMatcher mm(clips, {0, 1, 2, 3});
  EXPECT_EQ(mm.frames(), 2 * 4 * 400) << "every frame and its mirror";
  const Features& f = clips[2].features;
  MatrixF control = control_rows(f);
  int searches = 0;
  Features out = mm.synthesize(control, regenerated_contacts(f), &searches);
  ASSERT_EQ(out.frames(), f.frames());
  EXPECT_EQ(searches, (f.frames() + 9) / 10);
  MatrixF truth(f.frames(), kFeatures), got(f.frames(), kFeatures);
  for (int t = 0; t < f.frames(); ++t)
    for (int k = 0; k < kFeatures; ++k) {
      truth(t, k) = float(f.row(t)[k]);
      got(t, k) = float(out.row(t)[k]);
    }
  for (int t = 0; t < f.frames(); ++t)
    for (int k = 0; k < 3; ++k) ASSERT_EQ(out.row(t)[kFeatVelX + k], double(control(t, k))) << "root = request";
  MatrixF err = joint_errors_cm(truth, got);
  EXPECT_LT(err.mean(), 3.0) << "the nearest frames come from the same walk";
}

TEST(MotionMatching, TransitionsAreBlendedNotJumps) {
  std::vector<DatasetClip> clips = walks();
  MotionMatcher mm(clips, {0, 1, 2, 3});
  // A request that changes speed every second forces jumps between clips.
  const int n = 600;
  MatrixF control(n, 3);
  for (int t = 0; t < n; ++t) {
    control(t, 0) = 0;
    control(t, 1) = float((t / 60) % 2 ? 0.03 : 0.012);
    control(t, 2) = 0;
  }
  Contacts contacts = regenerated_contacts(clips[1].features);
  contacts.resize(n, contacts.back());
  Features out = mm.synthesize(control, contacts);
  double worst = 0;
  for (int t = 1; t < n; ++t)
    for (int k = 3; k < 66; ++k) worst = std::max(worst, std::abs(out.row(t)[k] - out.row(t - 1)[k]));
  EXPECT_LT(worst, 0.08) << "no joint jumps more than 8 cm in one frame";
}
