#include <gtest/gtest.h>

#include <cstdlib>

#include "core/error.h"
#include "motion/bvh.h"
#include "motion/pose_fit.h"
#include "motion/rig_map.h"
#include "motion/synthetic.h"
#include "test_support.h"

using namespace strider;

namespace {

std::string two_joint_bvh(const std::string& root_channels, const std::string& child_channels,
                          const std::string& rows, const std::string& nl = "\n") {
  std::string s = "HIERARCHY" + nl + "ROOT Hips" + nl + "{" + nl + "  OFFSET 0 0 0" + nl + "  CHANNELS " +
                  root_channels + nl + "  JOINT Knee" + nl + "  {" + nl + "    OFFSET 0 -10 0" + nl +
                  "    CHANNELS " + child_channels + nl + "    End Site" + nl + "    {" + nl +
                  "      OFFSET 0 -10 0" + nl + "    }" + nl + "  }" + nl + "}" + nl + "MOTION" + nl;
  return s + rows;
}

double qdist(const Quat& a, const Quat& b) { return 1 - std::abs(glm::dot(a, b)); }

}  // namespace

TEST(Bvh, ReadsHierarchyMotionAndCrlf) {
  test::ScratchDir dir;
  std::string nl = "\r\n";
  std::string rows = "Frames: 2" + nl + "Frame Time: 0.0333333" + nl + "0 100 0 0 0 0 0 0 0" + nl +
                     "5 100 0 90 0 0 90 0 0" + nl;
  Clip c = read_bvh(dir.write("a.bvh", two_joint_bvh("6 Xposition Yposition Zposition Zrotation Xrotation Yrotation",
                                                     "3 Xrotation Yrotation Zrotation", rows, nl)));
  ASSERT_EQ(c.frames(), 2);
  EXPECT_EQ(c.fps, 30);
  ASSERT_EQ(c.skeleton.size(), 2);
  EXPECT_TRUE(c.skeleton.has_end_site[1]);
  std::vector<Vec3> p;
  std::vector<Quat> g;
  forward_kinematics(c, 1, p, &g);
  EXPECT_LT(glm::length(p[1] - Vec3(15, 100, 0)), 1e-9);  // Rz(90)·(0,-10,0) = (10,0,0)
  Vec3 tip = p[1] + g[1] * c.skeleton.end_sites[1];
  EXPECT_LT(glm::length(tip - Vec3(15, 100, -10)), 1e-9);
}

TEST(Bvh, ChannelOrderIsRespected) {
  test::ScratchDir dir;
  std::string rows = "Frames: 1\nFrame Time: 0.0166667\n1 2 3 30 40 50 10 20 30\n";
  Clip zxy = read_bvh(dir.write("z.bvh", two_joint_bvh("6 Xposition Yposition Zposition Zrotation Xrotation Yrotation",
                                                       "3 Yrotation Zrotation Xrotation", rows)));
  EXPECT_EQ(zxy.fps, 60);
  Quat root = euler_to_quat("ZXY", glm::radians(Vec3(30, 40, 50)));
  Quat knee = euler_to_quat("YZX", glm::radians(Vec3(10, 20, 30)));
  EXPECT_LT(qdist(zxy.rotation(0, 0), root), 1e-12);
  EXPECT_LT(qdist(zxy.rotation(0, 1), knee), 1e-12);
  // Channels may interleave positions and rotations in any order.
  rows = "Frames: 1\nFrame Time: 0.0166667\n30 1 40 2 50 3 10 20 30\n";
  Clip mixed = read_bvh(dir.write("m.bvh", two_joint_bvh("6 Zrotation Xposition Xrotation Yposition Yrotation Zposition",
                                                         "3 Yrotation Zrotation Xrotation", rows)));
  EXPECT_LT(qdist(mixed.rotation(0, 0), root), 1e-12);
  EXPECT_LT(glm::length(mixed.translation(0, 0) - Vec3(1, 2, 3)), 1e-12);
}

TEST(Bvh, PositionChannelsOnChildReplaceOffset) {
  test::ScratchDir dir;
  std::string rows = "Frames: 1\nFrame Time: 0.0166667\n0 0 0 0 0 0 4 -7 0 0 0 0\n";
  Clip c = read_bvh(dir.write("p.bvh", two_joint_bvh("6 Xposition Yposition Zposition Zrotation Xrotation Yrotation",
                                                     "6 Xposition Yposition Zposition Zrotation Xrotation Yrotation", rows)));
  EXPECT_LT(glm::length(c.translation(0, 1) - Vec3(4, -7, 0)), 1e-12);
}

TEST(Bvh, WriteThenReadEqualsSource) {
  test::ScratchDir dir;
  JointMotion m = test::walking_motion(90, 1.3, 0.4);
  Clip src = joints_to_clip(m);
  write_bvh(dir / "walk.bvh", src);
  Clip back = read_bvh(dir / "walk.bvh", 1.0);
  ASSERT_EQ(back.frames(), src.frames());
  ASSERT_EQ(back.skeleton.names, src.skeleton.names);
  EXPECT_EQ(back.skeleton.parents, src.skeleton.parents);
  EXPECT_NEAR(back.fps, 60, 1e-9);
  double worst = 0;
  std::vector<Vec3> a, b;
  for (int f = 0; f < src.frames(); ++f) {
    forward_kinematics(src, f, a);
    forward_kinematics(back, f, b);
    for (size_t j = 0; j < a.size(); ++j) worst = std::max(worst, glm::length(a[j] - b[j]));
    for (int j = 0; j < src.skeleton.size(); ++j) EXPECT_LT(qdist(src.rotation(f, j), back.rotation(f, j)), 1e-10);
  }
  EXPECT_LT(worst, 1e-6);
  // The fitted skeleton reproduces the joints it was fitted to (rigid synthetic bones
  // except the stylised leg swing, which changes bone lengths by a few centimetres).
  FitError e = fit_error(back, m);
  EXPECT_LT(e.mean_m, 0.03);
}

TEST(Bvh, BadInput) {
  test::ScratchDir dir;
  std::string ch6 = "6 Xposition Yposition Zposition Zrotation Xrotation Yrotation", ch3 = "3 Zrotation Xrotation Yrotation";
  struct Case {
    std::string rows, expect;
  } cases[] = {
      {"Frames: 999999999999\nFrame Time: 0.01\n", "absurd frame count"},
      {"Frames: -3\nFrame Time: 0.01\n", "absurd frame count"},
      {"Frames: 3\nFrame Time: 0.01\n0 0 0 0 0 0 0 0 0\n", "file ends after 1 of the 3 frames"},
      {"Frames: 1\nFrame Time: 0.01\n0 0 0 0 0 nan 0 0 0\n", "bad.bvh:19: frame 0: expected a finite number"},
      {"Frames: 1\nFrame Time: 0.01\n0 0 0 0 0 0 0 0\n", "expected 9 values, found 8"},
      {"Frames: 1\nFrame Time: 0\n0 0 0 0 0 0 0 0 0\n", "Frame Time"},
      {"Frames: 1\nFrame Time: 0.01\n0 0 0 0 0 0 0 0 0\n1 1 1 1 1 1 1 1 1\n", "more frame rows"},
  };
  for (const Case& c : cases) {
    try {
      read_bvh(dir.write("bad.bvh", two_joint_bvh(ch6, ch3, c.rows)));
      ADD_FAILURE() << "expected: " << c.expect;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << e.what();
    }
  }
  try {
    read_bvh(dir.write("ch.bvh", two_joint_bvh(ch6, "3 Zrotation Qrotation Yrotation", "Frames: 1\n")));
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ch.bvh:9: CHANNELS: unknown channel 'qrotation'"), std::string::npos) << e.what();
  }
}

// A stretching shin (as a decoder's bones stretch) costs the ankle its
// length difference. The foot is aimed from where the skeleton put the
// ankle, and it stands across the shin, so the toe misses by much less; aimed
// from the source's ankle, as before, the toe missed by the ankle's miss.
TEST(Bvh, AStretchedBoneIsNotHandedDownWhereTheChainBends) {
  // A walk on a rigid skeleton (the synthetic walk's own bones vary): its BVH's joints.
  const Clip rigid = joints_to_clip(test::walking_motion(120, 1.3, 0.2));
  JointMotion m = extract_joints(rigid, detect_rig(rigid.skeleton, ""));
  for (int f = 0; f < m.frames(); ++f) {
    const Vec3 stretch = (m.at(f, kLAnkle) - m.at(f, kLKnee)) * (f % 2 ? 0.12 : -0.12);
    for (int j : {kLAnkle, kLToe}) m.positions[size_t(f) * kJoints + size_t(j)] += stretch;
  }
  const Clip clip = joints_to_clip(m);
  const JointMotion got = extract_joints(clip, detect_rig(clip.skeleton, ""));
  double ankle = 0, toe = 0, other = 0;
  for (int f = 0; f < m.frames(); ++f) {
    ankle += glm::length(got.at(f, kLAnkle) - m.at(f, kLAnkle));
    toe += glm::length(got.at(f, kLToe) - m.at(f, kLToe));
    other = std::max(other, double(glm::length(got.at(f, kRToe) - m.at(f, kRToe))));
  }
  EXPECT_GT(ankle / m.frames(), 0.03) << "the shin's stretch shows at the ankle";
  EXPECT_LT(toe, 0.5 * ankle) << "and is not handed down to the toe";
  EXPECT_LT(other, 1e-6) << "the other leg keeps its bones";
}

// The route the docs give for Blender: tools/blender_import.py (Debian 12's
// Blender 3.4 BVH importer cannot open a file by itself), checked by
// tools/blender_check.py: 60 fps, the clip's frames, upright, walking.
TEST(Bvh, OpensInBlenderWhenInstalled) {
  if (std::system("command -v blender > /dev/null 2>&1") != 0) GTEST_SKIP() << "Blender is not installed";
  test::ScratchDir dir;
  write_bvh(dir / "walk.bvh", joints_to_clip(test::walking_motion(150, 1.3, 0.2)));
  const std::string cmd = "blender -b --factory-startup --python-exit-code 3 --python " + std::string(STRIDER_TEST_DIR) +
                          "/../tools/blender_check.py -- " + (dir / "walk.bvh").string() + " --frames 150";
  std::string log;  // Blender's own output, shown when the check fails
  EXPECT_EQ(test::run_shell(cmd, &log), 0) << cmd << "\n" << (log.size() > 3000 ? log.substr(log.size() - 3000) : log);
}
