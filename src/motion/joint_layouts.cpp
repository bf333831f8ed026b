#include "motion/joint_layouts.h"

#include <toml++/toml.h>

#include <cmath>

#include "core/error.h"
#include "motion/clip_checks.h"
#include "core/files.h"
#include "core/text.h"

namespace strider {

namespace {

constexpr JointBlend at(int j) { return {j, j, 0}; }
constexpr JointBlend between(int a, int b, double t) { return {a, b, t}; }
constexpr double kForearmToTip = 0.4;  // a hand tip past the wrist, as a share of the forearm (no hand joint)
// Human3.6M's head top (its 'Head' Site) lies about as far above its 'Head'
// as that lies above its 'Neck' (115 and 121 mm in its skeleton).
constexpr double kHeadTopPastHead = 0.95;
// Its toe Site lies past the toe base by 0.46 of ankle to toe base (75 and 162 mm).
constexpr double kToeSitePastToe = 0.46;

// SMPL body joint order (HumanML3D's 22 are its first 22).
enum Smpl : int {
  kPelvis, kLHipS, kRHipS, kSpine1, kLKneeS, kRKneeS, kSpine2, kLAnkleS, kRAnkleS, kSpine3, kLFootS, kRFootS,
  kNeckS, kLCollar, kRCollar, kHeadS, kLShoulderS, kRShoulderS, kLElbowS, kRElbowS, kLWristS, kRWristS, kLHandS, kRHandS
};
const std::vector<std::string> kSmplNames = {
    "pelvis", "l_hip",  "r_hip",  "spine1",     "l_knee",     "r_knee",  "spine2",  "l_ankle", "r_ankle", "spine3",  "l_foot",  "r_foot",
    "neck",   "l_collar", "r_collar", "head", "l_shoulder", "r_shoulder", "l_elbow", "r_elbow", "l_wrist", "r_wrist", "l_hand", "r_hand"};

std::array<JointBlend, kJoints> smpl_as21(bool hands) {
  std::array<JointBlend, kJoints> s = {
      at(kPelvis),    at(kLHipS),    at(kLKneeS),  at(kLAnkleS), at(kLFootS), at(kRHipS),       at(kRKneeS),
      at(kRAnkleS),   at(kRFootS),   at(kSpine1),  at(kSpine3),  at(kNeckS),  at(kHeadS),       at(kLShoulderS),
      at(kLElbowS),   at(kLWristS),  {},           at(kRShoulderS), at(kRElbowS), at(kRWristS), {}};
  // A hand tip one hand (wrist to hand joint) past the hand joint, or 40 % of a forearm past the wrist.
  s[kLHandTip] = hands ? between(kLHandS, kLWristS, -1) : between(kLWristS, kLElbowS, -kForearmToTip);
  s[kRHandTip] = hands ? between(kRHandS, kRWristS, -1) : between(kRWristS, kRElbowS, -kForearmToTip);
  return s;
}

std::vector<JointBlend> smpl_from21(int joints) {
  std::vector<JointBlend> f = {at(kHips),   at(kLHip),     at(kRHip),   at(kLowerBack), at(kLKnee),     at(kRKnee),
                               between(kLowerBack, kSpine, 0.5),        at(kLAnkle),    at(kRAnkle),    at(kSpine),
                               at(kLToe),   at(kRToe),     at(kNeck),   between(kNeck, kLShoulder, 0.5),
                               between(kNeck, kRShoulder, 0.5),         at(kHead),      at(kLShoulder), at(kRShoulder),
                               at(kLElbow), at(kRElbow),   at(kLWrist), at(kRWrist),    between(kLWrist, kLHandTip, 0.5),
                               between(kRWrist, kRHandTip, 0.5)};
  f.resize(size_t(joints));
  return f;
}

// Human3.6M's 17 evaluation joints, VideoPose3D's order and names.
const std::vector<std::string> kH36m17Names = {"hip",   "r_hip",  "r_knee",    "r_foot",     "l_hip",      "l_knee",
                                               "l_foot", "spine", "thorax",    "neck_nose",  "head",       "l_shoulder",
                                               "l_elbow", "l_wrist", "r_shoulder", "r_elbow", "r_wrist"};
// H3.6M's spine joints sit higher than CMU's: its 'Spine' (17: 7) is at the
// CMU thorax, its 'Thorax' at the neck, its 'Neck/Nose' at the head, so
// strider's lower back lies halfway from the hips to its 'Spine'.
const std::array<JointBlend, kJoints> kH36m17As21 = {
    at(0),  at(4),  at(5),  at(6), {kDerivedToe, 0, 0}, at(1), at(2), at(3), {kDerivedToe, 0, 0}, between(0, 7, 0.5), at(7),
    at(8),  at(9),  at(11), at(12), at(13), between(13, 12, -kForearmToTip), at(14), at(15), at(16), between(16, 15, -kForearmToTip)};
const std::vector<JointBlend> kH36m17From21 = {
    at(kHips),  at(kRHip),  at(kRKnee),  at(kRAnkle), at(kLHip),       at(kLKnee),  at(kLAnkle),
    at(kSpine), at(kNeck),  at(kHead),   between(kHead, kNeck, -kHeadTopPastHead), at(kLShoulder),
    at(kLElbow), at(kLWrist), at(kRShoulder), at(kRElbow), at(kRWrist)};

// Human3.6M's full skeleton (its mocap's 32 joints; the Sites and the
// collars sit at or near their parents).
const std::vector<std::string> kH36m32Names = {
    "Hips",          "RightUpLeg",    "RightLeg",       "RightFoot",         "RightToeBase",  "RightToeBase_Site", "LeftUpLeg",
    "LeftLeg",       "LeftFoot",      "LeftToeBase",    "LeftToeBase_Site",  "Spine",         "Spine1",            "Neck",
    "Head",          "Head_Site",     "LeftShoulder",   "LeftArm",           "LeftForeArm",   "LeftHand",          "LeftHandThumb",
    "LeftHandThumb_Site", "L_Wrist_End", "L_Wrist_End_Site", "RightShoulder", "RightArm",     "RightForeArm",      "RightHand",
    "RightHandThumb", "RightHandThumb_Site", "R_Wrist_End", "R_Wrist_End_Site"};
const std::array<JointBlend, kJoints> kH36m32As21 = {
    at(0),  at(6),  at(7),  at(8),  at(9),  at(1),  at(2),  at(3),  at(4),  between(0, 12, 0.5), at(12),
    at(13), at(14), at(17), at(18), at(19), at(22), at(25), at(26), at(27), at(30)};
// Written: 'Spine' at the hips and the collars at the neck, as H3.6M's
// skeleton has them; the thumbs at the wrist and their Sites at the hand tip.
const std::vector<JointBlend> kH36m32From21 = {
    at(kHips),      at(kRHip),      at(kRKnee),     at(kRAnkle),    at(kRToe),     between(kRToe, kRAnkle, -kToeSitePastToe),
    at(kLHip),      at(kLKnee),     at(kLAnkle),    at(kLToe),      between(kLToe, kLAnkle, -kToeSitePastToe),
    at(kHips),      at(kSpine),     at(kNeck),      at(kHead),      between(kHead, kNeck, -kHeadTopPastHead),
    at(kNeck),      at(kLShoulder), at(kLElbow),    at(kLWrist),    at(kLWrist),   at(kLHandTip), at(kLHandTip), at(kLHandTip),
    at(kNeck),      at(kRShoulder), at(kRElbow),    at(kRWrist),    at(kRWrist),   at(kRHandTip), at(kRHandTip), at(kRHandTip)};

std::vector<std::string> cmu21_names() { return {kJointNames.begin(), kJointNames.end()}; }
std::array<JointBlend, kJoints> identity_as21() {
  std::array<JointBlend, kJoints> a{};
  for (int j = 0; j < kJoints; ++j) a[size_t(j)] = at(j);
  return a;
}
std::vector<JointBlend> identity_from21() {
  const std::array<JointBlend, kJoints> a = identity_as21();
  return {a.begin(), a.end()};
}

}  // namespace

const std::vector<JointLayout>& joint_layouts() {
  static const std::vector<JointLayout> kLayouts = {
      {"cmu21", "strider's 21 joints (docs/motion.md)", kJoints, 60, cmu21_names(), identity_as21(), identity_from21()},
      {"smpl22", "SMPL body joints in HumanML3D / MDM / T2M-GPT order", 22, 20, {kSmplNames.begin(), kSmplNames.begin() + 22},
       smpl_as21(false), smpl_from21(22)},
      {"smpl24", "the 24 SMPL joints (body and hands)", 24, 30, kSmplNames, smpl_as21(true), smpl_from21(24)},
      {"h36m17", "Human3.6M's 17 evaluation joints (VideoPose3D order)", 17, 50, kH36m17Names, kH36m17As21, kH36m17From21},
      {"h36m32", "Human3.6M's 32-joint skeleton", 32, 50, kH36m32Names, kH36m32As21, kH36m32From21},
  };
  return kLayouts;
}

const JointLayout* find_joint_layout(const std::string& name) {
  for (const JointLayout& l : joint_layouts())
    if (l.name == name) return &l;
  return nullptr;
}

bool is_joint_layout_file(const std::string& layout) {
  return layout.size() > 5 && to_lower(layout.substr(layout.size() - 5)) == ".toml";
}

std::string joint_layout_list() {
  std::string names;
  for (const JointLayout& l : joint_layouts()) names += (names.empty() ? "" : ", ") + l.name + " (" + std::to_string(l.joints) + ")";
  return names;
}

Vec3 derive_toe(const Vec3& knee, const Vec3& ankle, const Vec3& l_hip, const Vec3& r_hip) {
  const Vec3 up(0, 1, 0);
  Vec3 forward = glm::cross(l_hip - r_hip, up);
  const double shin = glm::length(knee - ankle);
  if (!(shin > 0)) return ankle;
  const Vec3 s = (knee - ankle) / shin;
  Vec3 f = forward - glm::dot(forward, s) * s;
  if (glm::length(f) < 1e-9) f = glm::cross(l_hip - r_hip, s);  // shin along the facing: turn about the hip axis
  if (glm::length(f) < 1e-9) return ankle;
  return ankle + kToeOfShin * shin * glm::normalize(f);
}

namespace {

// One of the array's joints: a name from `names` (any case) or a 0-based index.
int layout_joint(const toml::node& n, const JointLayout& l, const Where& w) {
  if (auto i = n.value<int64_t>()) {
    if (*i < 0 || *i >= l.joints) fail(w, "joint index " + std::to_string(*i) + " (expected 0 to " + std::to_string(l.joints - 1) + ")");
    return int(*i);
  }
  if (auto s = n.value<std::string>()) {
    for (int j = 0; j < l.joints; ++j)
      if (to_lower(l.names[size_t(j)]) == to_lower(*s)) return j;
    fail(w, "'" + printable(*s) + "' is not in names");
  }
  fail(w, "expected a joint of names (by name or 0-based index) or [a, b, at]");
}

}  // namespace

JointLayout read_joint_layout(const std::filesystem::path& path) {
  const std::string file = path.string();
  require_regular_file(path);  // a FIFO would block toml++
  toml::table t;
  try {
    t = toml::parse_file(file);
  } catch (const toml::parse_error& e) {
    fail({file, int(e.source().begin.line)}, std::string(e.description()));
  } catch (const std::exception& e) {
    fail({file}, std::string("cannot read joint layout: ") + e.what());
  }
  JointLayout l;
  l.name = path.stem().string();
  l.description = "joint layout " + file;
  auto line = [](const toml::node& n) { return int(n.source().begin.line); };
  for (auto&& [key, node] : t)
    if (key != "name" && key != "fps" && key != "names" && key != "joints")
      fail({file, line(node), std::string(key.str())}, "unknown key (expected name, fps, names, [joints])");
  if (const toml::node* n = t.get("name")) {
    auto v = n->value<std::string>();
    if (!v || v->empty()) fail({file, line(*n), "name"}, "expected a string");
    l.name = printable(*v);
  }
  const toml::node* fps = t.get("fps");
  if (!fps) fail({file, 0, "fps"}, "missing: the frame rate its arrays are written at");
  auto rate = fps->value<double>();
  if (!rate || !is_frame_rate(*rate)) fail({file, line(*fps), "fps"}, "expected a frame rate in " STRIDER_FRAME_RATE_RANGE);
  l.fps = *rate;
  const toml::array* names = t["names"].as_array();
  if (!names) fail({file, t.get("names") ? line(*t.get("names")) : 0, "names"}, "missing: the array's joints, in order, as a list of strings");
  if (names->size() < 4 || names->size() > 1000)
    fail({file, line(*t.get("names")), "names"}, std::to_string(names->size()) + " joints (expected 4 to 1000)");
  for (const toml::node& n : *names) {
    auto v = n.value<std::string>();
    if (!v || v->empty()) fail({file, line(n), "names"}, "expected joint names (strings)");
    for (const std::string& seen : l.names)
      if (to_lower(seen) == to_lower(*v)) fail({file, line(n), "names"}, "'" + printable(*v) + "' is named twice");
    l.names.push_back(*v);
  }
  l.joints = int(l.names.size());
  const toml::table* joints = t["joints"].as_table();
  if (!joints) fail({file, 0, "joints"}, "missing [joints] table placing the 21 joints");
  std::array<bool, kJoints> given{};
  for (auto&& [key, node] : *joints) {
    const std::string field = "joints." + std::string(key.str());
    const Where w{file, line(node), field};
    const int j = joint_index(std::string(key.str()));
    if (j < 0) fail(w, "not one of the 21 joints (docs/joint-maps.md lists them)");
    if (const toml::array* a = node.as_array()) {
      auto t_at = a->size() == 3 ? (*a)[2].value<double>() : std::nullopt;
      if (!t_at || !std::isfinite(*t_at) || std::abs(*t_at) > 10) fail(w, "expected [a, b, at]: two joints and a number in [-10, 10]");
      l.source[size_t(j)] = {layout_joint((*a)[0], l, w), layout_joint((*a)[1], l, w), *t_at};
    } else {
      l.source[size_t(j)] = at(layout_joint(node, l, w));
    }
    given[size_t(j)] = true;
  }
  std::string missing;
  for (int j = 0; j < kJoints; ++j) {
    if (given[size_t(j)]) continue;
    if (j == kLToe || j == kRToe) {
      l.source[size_t(j)] = {kDerivedToe, 0, 0};
    } else if (j == kLHandTip || j == kRHandTip) {
      const bool left = j == kLHandTip;
      if (!given[left ? kLWrist : kRWrist] || !given[left ? kLElbow : kRElbow]) continue;  // reported with them
      const JointBlend wrist = l.source[left ? kLWrist : kRWrist], elbow = l.source[left ? kLElbow : kRElbow];
      if (wrist.at != 0 || elbow.at != 0) fail({file, 0, "joints." + std::string(kJointNames[j])}, "missing (the wrist or elbow is a blend, so it cannot be derived)");
      l.source[size_t(j)] = between(wrist.a, elbow.a, -kForearmToTip);
    } else {
      missing += std::string(missing.empty() ? "" : ", ") + kJointNames[j];
    }
  }
  if (!missing.empty()) fail({file, 0, "joints"}, "does not place: " + missing + " (only toes and hand tips may be left out)");
  return l;
}

}  // namespace strider
