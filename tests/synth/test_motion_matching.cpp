// Motion matching: replaying a database clip's own control and contacts
// finds that clip again; the root follows the request; transitions are smooth.
#include <gtest/gtest.h>

#include "motion/features.h"
#include "motion/synthetic.h"
#include "synth/footstep_net.h"
#include "synth/metrics.h"
#include "synth/motion_matching.h"
#include "synthetic_clips.h"

using namespace strider;

namespace {
std::vector<DatasetClip> walks() {
  std::vector<DatasetClip> clips;
  // Strides grow with speed, so each walk has its own poses: playing the
  // wrong one, or cutting between two, shows in the joints.
  for (int i = 0; i < 4; ++i)
    clips.push_back(test::walking_clip("01_0" + std::to_string(i + 1), 400, 0.7 + 0.4 * i, 0.25 * (i - 1.5), true));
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
  // Without that walk in the database the nearest frames are another
  // walk's, and the same measure sees it.
  MotionMatcher without(clips, {0, 1, 3});
  Features other = without.synthesize(control, regenerated_contacts(f));
  for (int t = 0; t < f.frames(); ++t)
    for (int k = 0; k < kFeatures; ++k) got(t, k) = float(other.row(t)[k]);
  EXPECT_GT(joint_errors_cm(truth, got).mean(), 2 * err.mean() + 1.0) << "another walk's frames";  // measured 0.0 and 2.9 cm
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
  // A cut shows as a spike in a joint's acceleration (the walk's own peaks
  // are about 0.4 cm/frame²); its frame-to-frame speed alone hides it among
  // the swinging feet.
  auto worst_jump = [&](const Features& out) {
    double worst = 0;
    for (int t = 1; t + 1 < n; ++t)
      for (int k = 3; k < 66; ++k) worst = std::max(worst, std::abs(out.row(t + 1)[k] - 2 * out.row(t)[k] + out.row(t - 1)[k]));
    return worst;
  };
  const double blended = worst_jump(mm.synthesize(control, contacts));
  // The same request with hard cuts: the jumps the blend hides are there.
  MatchingOptions cuts;
  cuts.blend = 0;
  const double cut = worst_jump(MotionMatcher(clips, {0, 1, 2, 3}, cuts).synthesize(control, contacts));
  EXPECT_LT(blended, 0.03) << "no joint accelerates more than 3 cm/frame²";
  EXPECT_GT(cut, 2 * blended) << "hard cuts jump";  // measured 2.1 and 18.4 cm/frame²
}
