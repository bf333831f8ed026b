#include <gtest/gtest.h>

#include <array>
#include <stdexcept>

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

namespace {

// The synthetic walk's skeleton (pose_fit.h's node names) renamed node by
// node; nodes not named keep theirs.
Clip renamed_walk(const std::vector<std::pair<std::string, std::string>>& rename, const std::string& prefix = "") {
  Clip c = joints_to_clip(test::walking_motion(30));
  for (auto& name : c.skeleton.names) {
    for (const auto& [from, to] : rename)
      if (name == from) {
        name = to;
        break;
      }
    name = prefix + name;
  }
  return c;
}

// `c` less the leaf joint `leaf`, whose parent then ends in an End Site of
// no length, as Bandai's hands do.
Clip without_leaf(const Clip& c, int leaf) {
  Clip out = c;
  Skeleton& s = out.skeleton;
  const int n = c.skeleton.size();
  s.names.erase(s.names.begin() + leaf);
  s.parents.erase(s.parents.begin() + leaf);
  s.offsets.erase(s.offsets.begin() + leaf);
  s.end_sites.erase(s.end_sites.begin() + leaf);
  s.has_end_site.erase(s.has_end_site.begin() + leaf);
  for (int& p : s.parents) p -= p > leaf;
  const int parent = c.skeleton.parents[size_t(leaf)];
  s.has_end_site[size_t(parent)] = true;
  s.end_sites[size_t(parent)] = Vec3(0);
  out.translations.clear();
  out.rotations.clear();
  for (int f = 0; f < c.frames(); ++f)
    for (int j = 0; j < n; ++j)
      if (j != leaf) {
        out.translations.push_back(c.translation(f, j));
        out.rotations.push_back(c.rotation(f, j));
      }
  return out;
}

const RigMap& builtin_rig(const std::string& name) {
  for (const RigMap& r : builtin_rigs())
    if (r.name == name) return r;
  throw std::runtime_error("no built-in rig " + name);
}

// Writes `c` as a BVH in centimetres, reads it back as a user would (no
// joint map), and checks the rig it was taken for and that every joint lands
// where it lies on the synthetic walk's own skeleton (the hand tips too
// unless `tips` is false).
void expect_detected(const Clip& c, const std::string& rig, bool tips = true) {
  test::ScratchDir dir;
  Clip cm = c;
  scale_clip(cm, 100.0);
  write_bvh(dir / "rig.bvh", cm);
  const LoadedClip loaded = load_clip(dir / "rig.bvh");
  EXPECT_EQ(loaded.rig.name, rig);
  EXPECT_DOUBLE_EQ(guess_metres_per_unit(read_bvh(dir / "rig.bvh").skeleton, loaded.rig), 0.01) << rig;
  const JointMotion got = extract_joints(loaded.clip, loaded.rig);
  const JointMotion want = extract_joints(joints_to_clip(test::walking_motion(30)), builtin_rig("cgspeed_motionbuilder"));
  ASSERT_EQ(got.frames(), want.frames()) << rig;
  double worst = 0;
  for (int f = 0; f < want.frames(); ++f)
    for (int j = 0; j < kJoints; ++j)
      if (tips || (j != kLHandTip && j != kRHandTip)) worst = std::max(worst, double(glm::length(got.at(f, j) - want.at(f, j))));
  EXPECT_LT(worst, 1e-4) << rig << ": a joint moved " << worst << " m";
}

}  // namespace

// Every common humanoid naming reads without a joint map, each from a BVH
// written here with that family's names on the synthetic walk's skeleton.
TEST(RigMap, DetectsBandaiWithItsLengthlessHandEnds) {
  Clip c = renamed_walk({{"LeftUpLeg", "UpperLeg_L"},  {"LeftLeg", "LowerLeg_L"},   {"LeftFoot", "Foot_L"},      {"LeftToeBase", "Toes_L"},
                         {"RightUpLeg", "UpperLeg_R"}, {"RightLeg", "LowerLeg_R"},  {"RightFoot", "Foot_R"},     {"RightToeBase", "Toes_R"},
                         {"LowerBack", "Spine_helper"}, {"Spine", "Spine"},         {"Spine1", "Chest"},         {"Neck1", "Neck"},
                         {"LeftShoulder", "Shoulder_L"}, {"LeftArm", "UpperArm_L"}, {"LeftForeArm", "LowerArm_L"}, {"LeftHand", "Hand_L"},
                         {"RightShoulder", "Shoulder_R"}, {"RightArm", "UpperArm_R"}, {"RightForeArm", "LowerArm_R"}, {"RightHand", "Hand_R"}});
  // Bandai's hands have no joint past the wrist: drop the tips (right first,
  // so the left one's index holds), and the forearm continues instead.
  c = without_leaf(without_leaf(c, c.skeleton.find("RightHandIndex1")), c.skeleton.find("LeftHandIndex1"));
  expect_detected(c, "bandai", false);
  const JointMotion walk = extract_joints(joints_to_clip(test::walking_motion(30)), builtin_rig("cgspeed_motionbuilder"));
  const JointMotion m = extract_joints(c, detect_rig(c.skeleton, "bandai.bvh"));
  for (int f = 0; f < m.frames(); ++f)
    for (auto [tip, wrist, elbow] : {std::array<int, 3>{kLHandTip, kLWrist, kLElbow}, std::array<int, 3>{kRHandTip, kRWrist, kRElbow}}) {
      const Vec3 want = walk.at(f, wrist) + (walk.at(f, wrist) - walk.at(f, elbow)) * 0.65;
      EXPECT_LT(glm::length(m.at(f, tip) - want), 1e-9) << "frame " << f;
    }
}

TEST(RigMap, DetectsLafan1) {
  expect_detected(renamed_walk({{"LeftToeBase", "LeftToe"}, {"RightToeBase", "RightToe"}, {"LowerBack", "Hips_spine"}, {"Spine1", "Spine2"},
                                {"Neck1", "Neck"}, {"LeftHandIndex1", "LeftHandEnd"}, {"RightHandIndex1", "RightHandEnd"}}),
                  "lafan1");
}

TEST(RigMap, DetectsMixamoInAnyNamespace) {
  const std::vector<std::pair<std::string, std::string>> mixamo = {{"LowerBack", "Hips_spine"},
                                                                    {"Spine1", "Spine2"},
                                                                    {"Neck1", "Neck"},
                                                                    {"LeftHandIndex1", "LeftHandMiddle1"},
                                                                    {"RightHandIndex1", "RightHandMiddle1"}};
  expect_detected(renamed_walk(mixamo, "mixamorig:"), "mixamo");
  expect_detected(renamed_walk(mixamo, "mixamorig1:"), "mixamo");
  auto no_fingers = mixamo;
  no_fingers[3].second = "LeftHand_end", no_fingers[4].second = "RightHand_end";
  expect_detected(renamed_walk(no_fingers, "mixamorig:"), "mixamo_no_fingers");
}

TEST(RigMap, DetectsTheUnrealMannequin) {
  std::vector<std::pair<std::string, std::string>> unreal = {
      {"Hips", "pelvis"},        {"LeftUpLeg", "thigh_l"},       {"LeftLeg", "calf_l"},          {"LeftFoot", "foot_l"},
      {"LeftToeBase", "ball_l"}, {"RightUpLeg", "thigh_r"},      {"RightLeg", "calf_r"},         {"RightFoot", "foot_r"},
      {"RightToeBase", "ball_r"}, {"LowerBack", "pelvis_spine"}, {"Spine", "spine_01"},          {"Spine1", "spine_03"},
      {"Neck1", "neck_01"},      {"Head", "head"},               {"LeftShoulder", "clavicle_l"}, {"LeftArm", "upperarm_l"},
      {"LeftForeArm", "lowerarm_l"}, {"LeftHand", "hand_l"},     {"LeftHandIndex1", "middle_01_l"}, {"RightShoulder", "clavicle_r"},
      {"RightArm", "upperarm_r"}, {"RightForeArm", "lowerarm_r"}, {"RightHand", "hand_r"},       {"RightHandIndex1", "middle_01_r"}};
  expect_detected(renamed_walk(unreal), "unreal");
  for (auto& [from, to] : unreal)  // no middle finger: the tip is the hand's first child
    if (to == "middle_01_l" || to == "middle_01_r") to = to == "middle_01_l" ? "index_01_l" : "index_01_r";
  expect_detected(renamed_walk(unreal), "unreal_no_fingers");
}
