#include <gtest/gtest.h>

#include "core/error.h"
#include "motion/bvh.h"
#include "motion/load.h"
#include "motion/pose_fit.h"
#include "motion/synthetic.h"
#include "test_support.h"

using namespace strider;

namespace {

// The synthetic walk as a BVH whose joints carry unfamiliar names, in centimetres.
std::filesystem::path custom_rig_bvh(const test::ScratchDir& dir, const JointMotion& m) {
  Clip c = joints_to_clip(m);
  for (auto& n : c.skeleton.names) n = "rig_" + n;
  scale_clip(c, 100.0);
  write_bvh(dir / "custom.bvh", c);
  return dir / "custom.bvh";
}

}  // namespace

TEST(RigMap, UnknownRigListsTheJointsItCouldNotPlace) {
  test::ScratchDir dir;
  auto bvh = custom_rig_bvh(dir, test::walking_motion(30));
  try {
    load_motion(bvh);
    FAIL() << "expected an unknown-rig error";
  } catch (const InputError& e) {
    std::string msg = e.what();
    EXPECT_NE(msg.find("custom.bvh"), std::string::npos) << msg;
    EXPECT_NE(msg.find("unknown rig"), std::string::npos) << msg;
    EXPECT_NE(msg.find("l_knee"), std::string::npos) << msg;
    EXPECT_NE(msg.find("load.joint_map"), std::string::npos) << "names the option to set (the CLI labels it --joint-map): " << msg;
  }
}

TEST(RigMap, JointMapFilePlacesACustomRig) {
  test::ScratchDir dir;
  JointMotion m = test::walking_motion(60);
  auto bvh = custom_rig_bvh(dir, m);
  const char* names[] = {"Hips",        "LeftUpLeg",    "LeftLeg",        "LeftFoot", "LeftToeBase",  "RightUpLeg", "RightLeg",
                         "RightFoot",   "RightToeBase", "Spine",          "Spine1",   "Neck1",        "Head",       "LeftArm",
                         "LeftForeArm", "LeftHand",     "LeftHandIndex1", "RightArm", "RightForeArm", "RightHand",  "RightHandIndex1"};
  std::string map = "# test rig\nunits = 0.01\n[joints]\n";
  for (int j = 0; j < kJoints; ++j) map += std::string(kJointNames[j]) + " = \"rig_" + names[j] + "\"\n";
  LoadOptions o;
  o.joint_map = dir.write("rig.toml", map).string();
  JointMotion got = load_motion(bvh, o);
  ASSERT_EQ(got.frames(), m.frames());
  // The joints the custom rig's own skeleton encodes: the same BVH written
  // with strider's names, read by its built-in rig detection. (Not the source
  // motion itself: the rig's fixed bone lengths move joints up to 8 cm off it.)
  Clip fitted = joints_to_clip(m);
  JointMotion fitted_joints = extract_joints(fitted, detect_rig(fitted.skeleton, "fitted"));
  place_on_ground(fitted_joints);
  auto worst_from_fitted = [&](const JointMotion& j) {
    double worst = 0;
    for (size_t i = 0; i < j.positions.size(); ++i) worst = std::max(worst, glm::length(j.positions[i] - fitted_joints.positions[i]));
    return worst;
  };
  EXPECT_LT(worst_from_fitted(got), 1e-6);
  // The comparison sees a map that puts a joint on the wrong bone: knees swapped.
  std::string swapped = map;
  swapped.replace(swapped.find("rig_LeftLeg"), 11, "rig_RIGHTLEG");
  swapped.replace(swapped.find("rig_RightLeg"), 12, "rig_LeftLeg");
  swapped.replace(swapped.find("rig_RIGHTLEG"), 12, "rig_RightLeg");
  o.joint_map = dir.write("swapped.toml", swapped).string();
  EXPECT_GT(worst_from_fitted(load_motion(bvh, o)), 0.05);
  // A map naming a joint the clip lacks points at its own line (issue 17: it had none).
  std::string wrong = map;
  wrong.replace(wrong.find("rig_LeftLeg"), 11, "rig_LeftShin");
  o.joint_map = dir.write("wrong.toml", wrong).string();
  try {
    load_motion(bvh, o);
    ADD_FAILURE() << "a joint the clip lacks was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("wrong.toml:6: joints.l_knee: names source joints that"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("l_knee ('rig_LeftShin')"), std::string::npos) << e.what();
  }
}

TEST(RigMap, JointMapErrorsNameFileLineAndKey) {
  test::ScratchDir dir;
  auto expect_error = [&](const std::string& text, const std::string& want) {
    try {
      read_joint_map(dir.write("bad.toml", text));
      ADD_FAILURE() << "expected: " << want;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
    }
  };
  expect_error("[joints]\nelbow = \"x\"\n", "bad.toml:2: joints.elbow: not one of the 21 joints");
  expect_error("unit = 2\n[joints]\n", "bad.toml:1: unit: unknown key");
  expect_error("units = -1\n[joints]\n", "bad.toml:1: units");
  expect_error("[joints]\nhips = \"h\"\n", "does not map: l_hip");
  expect_error("[joints\n", "bad.toml:1");
}

TEST(RigMap, GuessesUnitsFromLegLength) {
  JointMotion m = test::walking_motion(5);
  for (double unit : {1.0, 0.01, 0.0254 / 0.45}) {
    Clip c = joints_to_clip(m);
    scale_clip(c, 1.0 / unit);  // file units
    EXPECT_NEAR(guess_metres_per_unit(c.skeleton, detect_rig(c.skeleton, "x")), unit, 1e-12);
  }
}

TEST(RigMap, DetectsTheCgspeed3dsMaxNaming) {
  // The cgspeed "3dsMax-friendly" names of the CMU skeleton, on our exported hierarchy.
  Clip c = joints_to_clip(test::walking_motion(5));
  const std::pair<const char*, const char*> rename[] = {{"LeftUpLeg", "LeftHip"},       {"LeftLeg", "LeftKnee"},
                                                        {"LeftFoot", "LeftAnkle"},      {"LeftToeBase", "LeftToe"},
                                                        {"RightUpLeg", "RightHip"},     {"RightLeg", "RightKnee"},
                                                        {"RightFoot", "RightAnkle"},    {"RightToeBase", "RightToe"},
                                                        {"LowerBack", "lowerback"},     {"Spine", "Chest"},
                                                        {"Spine1", "Chest2"},           {"Neck1", "Neck"},
                                                        {"LeftShoulder", "LeftCollar"}, {"LeftArm", "LeftShoulder"},
                                                        {"LeftForeArm", "LeftElbow"},   {"LeftHand", "LeftWrist"},
                                                        {"LeftHandIndex1", "lhand"},    {"RightShoulder", "RightCollar"},
                                                        {"RightArm", "RightShoulder"},  {"RightForeArm", "RightElbow"},
                                                        {"RightHand", "RightWrist"},    {"RightHandIndex1", "rhand"}};
  for (auto& name : c.skeleton.names)
    for (auto [from, to] : rename)
      if (name == from) {
        name = to;
        break;
      }
  const RigMap& rig = detect_rig(c.skeleton, "max.bvh");
  EXPECT_EQ(rig.name, "cgspeed_3dsmax");
  JointMotion m = extract_joints(c, rig);
  // 'lhand:end' is the End Site of lhand: 5 cm past the hand joint along the arm.
  EXPECT_NEAR(glm::length(m.at(0, kLHandTip) - m.at(0, kLWrist)), 0.10 + 0.05, 0.03);
}
