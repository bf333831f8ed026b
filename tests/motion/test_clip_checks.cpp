// Bind-pose first frames and teleports (motion/clip_checks.h), on synthetic
// walks and on cgspeed's MotionBuilder-friendly BVH files, which all start
// with a T-pose.
#include <gtest/gtest.h>

#include "motion/clip_checks.h"
#include "motion/load.h"
#include "motion/synthetic.h"
#include "test_support.h"

using namespace strider;

namespace {

// Frame f of `m` becomes a T-pose at the walk's root: arms straight out sideways.
void make_t_pose(JointMotion& m, int f) {
  Vec3 root = m.at(f, kHips);
  auto pose = test::standing_pose();
  for (int j = 0; j < kJoints; ++j) m.at(f, j) = root + pose[size_t(j)] - pose[kHips];
  const int arms[2][4] = {{kLShoulder, kLElbow, kLWrist, kLHandTip}, {kRShoulder, kRElbow, kRWrist, kRHandTip}};
  const double reach[4] = {0.18, 0.45, 0.70, 0.80};
  for (int a = 0; a < 2; ++a)
    for (int k = 0; k < 4; ++k) m.at(f, arms[a][k]) = root + Vec3((a ? -1 : 1) * reach[k], 1.42 - 0.95, 0);
}

}  // namespace

TEST(ClipChecks, CleanWalkHasNoBindPoseNorTeleport) {
  JointMotion m = test::walking_motion(240, 1.4, 0.5);
  EXPECT_FALSE(check_first_frame(m).bind_pose);
  EXPECT_FALSE(is_t_pose(m, 0));
  EXPECT_TRUE(find_teleports(m).empty());
  // A fast run (6 m/s) is still no teleport.
  EXPECT_TRUE(find_teleports(test::walking_motion(120, 6.0)).empty());
}

TEST(ClipChecks, TPoseFirstFrameIsFoundAndDropped) {
  JointMotion m = test::walking_motion(120);
  make_t_pose(m, 0);
  EXPECT_TRUE(is_t_pose(m, 0));
  BindPoseCheck c = check_first_frame(m);
  ASSERT_TRUE(c.bind_pose);
  EXPECT_NE(c.reason.find("T-pose"), std::string::npos) << c.reason;
  Vec3 second = m.at(1, kLWrist);
  drop_first_frame(m);
  EXPECT_EQ(m.frames(), 119);
  EXPECT_EQ(m.at(0, kLWrist), second);
  EXPECT_FALSE(check_first_frame(m).bind_pose);
}

TEST(ClipChecks, HeldTPoseIsMotionNotABindFrame) {
  JointMotion m = test::walking_motion(120);
  for (int f = 0; f < 30; ++f) make_t_pose(m, f);  // a calibration pose held for half a second
  EXPECT_FALSE(check_first_frame(m).bind_pose);
}

TEST(ClipChecks, FirstFrameFarFromTheRestIsABindFrame) {
  JointMotion m = test::walking_motion(120);
  for (int j = 0; j < kJoints; ++j) m.at(0, j) += Vec3(2.6, 0, 0);  // the frame sits 2.6 m away, same pose
  BindPoseCheck c = check_first_frame(m);
  ASSERT_TRUE(c.bind_pose);
  EXPECT_NE(c.reason.find("2.60 m"), std::string::npos) << c.reason;
  // The same jump in the middle of the clip is a teleport there instead.
  JointMotion n = test::walking_motion(120);
  for (int f = 60; f < 120; ++f)
    for (int j = 0; j < kJoints; ++j) n.at(f, j) += Vec3(0, 0, 0.8);
  EXPECT_FALSE(check_first_frame(n).bind_pose);
  std::vector<Teleport> t = find_teleports(n);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].frame, 60);
  EXPECT_NEAR(t[0].metres, 0.8, 0.03);
  std::string line = describe_teleports("x.bvh", t, 60);
  EXPECT_NE(line.find("x.bvh: 1 root jump faster than 12 m/s"), std::string::npos) << line;
  EXPECT_NE(line.find("frame 60 (0.8"), std::string::npos) << line;
}

// CMU 16_15 holds its left arm straight out for its first two 120 fps frames.
TEST(ClipChecks, ABindPoseOfAFewFramesGoesWhole) {
  JointMotion m = test::walking_motion(120);
  for (int f = 0; f < 2; ++f) {
    JointMotion t = m;
    make_t_pose(t, f);
    for (int j : {int(kLElbow), int(kLWrist), int(kLHandTip)}) m.at(f, j) = t.at(f, j) + Vec3(0.0, 0.0, 0.01 * f);
  }
  BindPoseCheck c = check_first_frame(m);
  ASSERT_TRUE(c.bind_pose);
  EXPECT_EQ(c.frames, 2);
  EXPECT_NE(c.reason.find("into frame 2"), std::string::npos) << c.reason;
  Vec3 third = m.at(2, kLWrist);
  drop_first_frame(m, c.frames);
  EXPECT_EQ(m.frames(), 118);
  EXPECT_EQ(m.at(0, kLWrist), third);
  EXPECT_FALSE(check_first_frame(m).bind_pose);
  // No more than kMaxBindFrames: a clip whose first four frames are off is left as it is.
  JointMotion long_bind = test::walking_motion(120);
  for (int f = 0; f <= kMaxBindFrames; ++f)
    for (int j : {int(kLElbow), int(kLWrist), int(kLHandTip)}) long_bind.at(f, j) += Vec3(0.5, 0.3, 0.0);
  EXPECT_FALSE(check_first_frame(long_bind).bind_pose);
}

TEST(ClipChecks, CgspeedFilesLoseTheirTPoseFrame) {
  auto cmu = test::cmu_dir();
  if (cmu.empty()) GTEST_SKIP() << "../shared/mocap/cmu not found";
  for (const char* name : {"08_05", "08_07", "08_11"}) {
    auto path = cmu / "cgspeed_mb" / (std::string(name) + ".bvh");
    LoadOptions keep;
    keep.keep_first_frame = true;
    LoadedClip raw = load_clip(path, keep);
    JointMotion kept_source = extract_joints(raw.clip, raw.rig);
    ASSERT_TRUE(is_t_pose(kept_source, 0)) << name << " should start with cgspeed's T-pose";
    EXPECT_TRUE(check_first_frame(kept_source).bind_pose) << name;
    JointMotion dropped = load_motion(path), kept = load_motion(path, keep);
    EXPECT_FALSE(is_t_pose(dropped, 0)) << name;
    EXPECT_TRUE(is_t_pose(kept, 0)) << name;
    // 120 → 60 fps: one source frame fewer is at most one 60 fps frame fewer.
    EXPECT_LE(kept.frames() - dropped.frames(), 1) << name;
    // The motion starts where the person stands: the first frame's hips are
    // within a step of the second's (the T-pose sat metres away).
    EXPECT_LT(glm::length(dropped.at(1, kHips) - dropped.at(0, kHips)), 0.1) << name;
  }
}

TEST(ClipChecks, CliSaysWhatItDroppedAndKeepsItWhenAsked) {
  auto cmu = test::cmu_dir();
  if (cmu.empty()) GTEST_SKIP() << "../shared/mocap/cmu not found";
  test::ScratchDir dir;
  std::string out;
  const std::string clip = (cmu / "cgspeed_mb" / "08_05.bvh").string();
  ASSERT_EQ(test::run_strider("features " + clip + " -o " + (dir / "a.npz").string(), &out), 0) << out;
  EXPECT_NE(out.find("08_05.bvh: dropped frame 0, a T-pose"), std::string::npos) << out;
  ASSERT_EQ(test::run_strider("features " + clip + " --keep-first-frame -o " + (dir / "b.npz").string(), &out), 0) << out;
  EXPECT_NE(out.find("kept (--keep-first-frame)"), std::string::npos) << out;
}
