#include "motion/rig_map.h"

#include <toml++/toml.h>

#include <cmath>

#include "core/error.h"
#include "core/files.h"
#include "core/option_label.h"
#include "core/text.h"

namespace strider {
namespace {

RigMap make(const char* name, std::array<std::string, kJoints> s, double units = 0) {
  RigMap r{name, std::move(s)};
  r.metres_per_unit = units;  // by name: an aggregate initializer put it into `lines` once that field came before it
  return r;
}

// A joint of `s` by name, case-insensitively; failing that, the first whose
// name after a namespace ("mixamorig:", "Armature|") is `name`.
int find_joint(const Skeleton& s, const std::string& name) {
  if (int j = s.find(name); j >= 0) return j;
  const std::string want = to_lower(name);
  for (int j = 0; j < s.size(); ++j) {
    const std::string& full = s.names[size_t(j)];
    const size_t cut = full.find_last_of(":|");
    if (cut != std::string::npos && to_lower(full.substr(cut + 1)) == want) return j;
  }
  return -1;
}

// Resolves "Name" / "Name:end" to (joint index, is_end); joint -1 if absent.
std::pair<int, bool> resolve(const Skeleton& s, const std::string& source) {
  std::string name = source;
  bool end = false;
  if (name.size() > 4 && to_lower(name.substr(name.size() - 4)) == ":end") {
    end = true;
    name.resize(name.size() - 4);
  }
  return {find_joint(s, name), end};
}

// A hand's tip past the wrist, as a share of the forearm, where a rig's End
// Site has no length (Bandai's hands): CMU's hand tips lie 0.63-0.69 of the
// forearm past the wrist (16_15, both hands).
constexpr double kTipOfParentBone = 0.65;

}  // namespace

const std::vector<RigMap>& builtin_rigs() {
  static const std::vector<RigMap> rigs = {
      // Joint = start of the named ASF bone (DESIGN.md's CMU correspondence).
      make("cmu_asf",
           {"root",      "lfemur", "ltibia",   "lfoot",   "ltoes",  "rfemur",    "rtibia",   "rfoot",   "rtoes",  "upperback", "thorax",
            "upperneck", "head",   "lhumerus", "lradius", "lwrist", "lhand:end", "rhumerus", "rradius", "rwrist", "rhand:end"},
           1.0),
      make("cgspeed_motionbuilder",
           {"Hips",        "LeftUpLeg",    "LeftLeg",      "LeftFoot", "LeftToeBase",  "RightUpLeg", "RightLeg",
            "RightFoot",   "RightToeBase", "Spine",        "Spine1",   "Neck1",        "Head",       "LeftArm",
            "LeftForeArm", "LeftHand",     "LeftHand:end", "RightArm", "RightForeArm", "RightHand",  "RightHand:end"}),
      make("cgspeed_3dsmax", {"Hips",       "LeftHip",   "LeftKnee",  "LeftAnkle",     "LeftToe",    "RightHip",   "RightKnee",
                              "RightAnkle", "RightToe",  "Chest",     "Chest2",        "Neck",       "Head",       "LeftShoulder",
                              "LeftElbow",  "LeftWrist", "lhand:end", "RightShoulder", "RightElbow", "RightWrist", "rhand:end"}),
      // Bandai Namco Research's motion datasets 1 and 2 (one aligned rig;
      // the hands end in a zero-length End Site).
      make("bandai",
           {"Hips",       "UpperLeg_L", "LowerLeg_L", "Foot_L",     "Toes_L",     "UpperLeg_R", "LowerLeg_R",
            "Foot_R",     "Toes_R",     "Spine",      "Chest",      "Neck",       "Head",       "UpperArm_L",
            "LowerArm_L", "Hand_L",     "Hand_L:end", "UpperArm_R", "LowerArm_R", "Hand_R",     "Hand_R:end"}),
      // Ubisoft's LAFAN1 and the rigs of Holden's Motion-Matching.
      make("lafan1",
           {"Hips",        "LeftUpLeg",    "LeftLeg",  "LeftFoot", "LeftToe",      "RightUpLeg", "RightLeg",
            "RightFoot",   "RightToe",     "Spine",    "Spine2",   "Neck",         "Head",       "LeftArm",
            "LeftForeArm", "LeftHand",     "LeftHand:end", "RightArm", "RightForeArm", "RightHand", "RightHand:end"}),
      // Mixamo, any namespace ("mixamorig:", "mixamorig1:"); with fingers, the
      // middle finger's base is the tip, without them the hand's end.
      make("mixamo",
           {"Hips",        "LeftUpLeg",    "LeftLeg",         "LeftFoot", "LeftToeBase",  "RightUpLeg", "RightLeg",
            "RightFoot",   "RightToeBase", "Spine",           "Spine2",   "Neck",         "Head",       "LeftArm",
            "LeftForeArm", "LeftHand",     "LeftHandMiddle1", "RightArm", "RightForeArm", "RightHand",  "RightHandMiddle1"}),
      make("mixamo_no_fingers",
           {"Hips",        "LeftUpLeg",    "LeftLeg",      "LeftFoot", "LeftToeBase",  "RightUpLeg", "RightLeg",
            "RightFoot",   "RightToeBase", "Spine",        "Spine2",   "Neck",         "Head",       "LeftArm",
            "LeftForeArm", "LeftHand",     "LeftHand:end", "RightArm", "RightForeArm", "RightHand",  "RightHand:end"}),
      // Unreal Engine's mannequin (UE4 and UE5 names). For the three- and
      // five-bone spines here, lower_back is the first spine bone above the
      // pelvis and spine the chest's, as CMU's upperback and thorax are.
      make("unreal",
           {"pelvis",     "thigh_l",    "calf_l",      "foot_l",     "ball_l",     "thigh_r",    "calf_r",
            "foot_r",     "ball_r",     "spine_01",    "spine_03",   "neck_01",    "head",       "upperarm_l",
            "lowerarm_l", "hand_l",     "middle_01_l", "upperarm_r", "lowerarm_r", "hand_r",     "middle_01_r"}),
      make("unreal_no_fingers",
           {"pelvis",     "thigh_l",    "calf_l",     "foot_l",     "ball_l",     "thigh_r",    "calf_r",
            "foot_r",     "ball_r",     "spine_01",   "spine_03",   "neck_01",    "head",       "upperarm_l",
            "lowerarm_l", "hand_l",     "hand_l:end", "upperarm_r", "lowerarm_r", "hand_r",     "hand_r:end"}),
      make("iclone_cc_base",
           {"CC_Base_Hip",       "CC_Base_L_Thigh",    "CC_Base_L_Calf",    "CC_Base_L_Foot",  "CC_Base_L_ToeBase", "CC_Base_R_Thigh",
            "CC_Base_R_Calf",    "CC_Base_R_Foot",     "CC_Base_R_ToeBase", "CC_Base_Spine01", "CC_Base_Spine02",   "CC_Base_NeckTwist02",
            "CC_Base_Head",      "CC_Base_L_Upperarm", "CC_Base_L_Forearm", "CC_Base_L_Hand",  "CC_Base_L_Mid1",    "CC_Base_R_Upperarm",
            "CC_Base_R_Forearm", "CC_Base_R_Hand",     "CC_Base_R_Mid1"}),
  };
  return rigs;
}

RigMap read_joint_map(const std::filesystem::path& path) {
  toml::table t;
  require_regular_file(path);  // a FIFO would block toml++
  try {
    t = toml::parse_file(path.string());
  } catch (const toml::parse_error& e) {
    fail({path.string(), int(e.source().begin.line)}, std::string(e.description()));
  } catch (const std::exception& e) {
    fail({path.string()}, std::string("cannot read joint map: ") + e.what());
  }
  RigMap rig;
  rig.name = path.stem().string();
  rig.file = path.string();
  for (auto&& [key, node] : t) {
    int line = int(node.source().begin.line);
    if (key == "units") {
      auto v = node.value<double>();
      // Above 1000 m a unit the 10 km check on every joint would blame the clip, not this map.
      if (!v || !(*v > 0 && *v <= 1000)) fail({path.string(), line, "units"}, "expected metres per file unit in (0, 1000]");
      rig.metres_per_unit = *v;
    } else if (key == "name") {
      auto v = node.value<std::string>();
      if (!v) fail({path.string(), line, "name"}, "expected a string");
      rig.name = *v;
    } else if (key != "joints") {
      fail({path.string(), line, std::string(key.str())}, "unknown key (expected units, name, [joints])");
    }
  }
  const toml::table* joints = t["joints"].as_table();
  if (!joints) fail({path.string(), 0, "joints"}, "missing [joints] table naming the 21 joints");
  for (auto&& [key, node] : *joints) {
    int line = int(node.source().begin.line);
    int j = joint_index(std::string(key.str()));
    if (j < 0) fail({path.string(), line, "joints." + std::string(key.str())}, "not one of the 21 joints (see docs/joint-maps.md)");
    auto v = node.value<std::string>();
    if (!v || v->empty()) fail({path.string(), line, "joints." + std::string(key.str())}, "expected a joint name string");
    rig.sources[j] = *v;
    rig.lines[size_t(j)] = line;
  }
  std::string missing;
  for (int j = 0; j < kJoints; ++j)
    if (rig.sources[j].empty()) missing += std::string(missing.empty() ? "" : ", ") + kJointNames[j];
  if (!missing.empty()) fail({path.string(), 0, "joints"}, "does not map: " + missing);
  return rig;
}

std::vector<std::string> missing_joints(const Skeleton& skeleton, const RigMap& rig) {
  std::vector<std::string> out;
  for (int j = 0; j < kJoints; ++j)
    if (resolve(skeleton, rig.sources[j]).first < 0) out.push_back(std::string(kJointNames[j]) + " (" + rig.sources[j] + ")");
  return out;
}

void check_joint_map_fits(const Skeleton& skeleton, const RigMap& rig, const std::string& clip) {
  int first = -1;
  std::string list;
  for (int j = 0; j < kJoints; ++j)
    if (resolve(skeleton, rig.sources[j]).first < 0) {
      if (first < 0) first = j;
      list += (list.empty() ? "" : ", ") + std::string(kJointNames[j]) + " ('" + rig.sources[j] + "')";
    }
  if (first >= 0)
    fail({rig.file, rig.lines[size_t(first)], "joints." + std::string(kJointNames[first])},
         "names source joints that " + clip + " lacks: " + list);
}

const RigMap& detect_rig(const Skeleton& skeleton, const std::string& file) {
  const RigMap* best = nullptr;
  std::vector<std::string> best_missing;
  for (const RigMap& rig : builtin_rigs()) {
    auto missing = missing_joints(skeleton, rig);
    if (missing.empty()) return rig;
    if (!best || missing.size() < best_missing.size()) {
      best = &rig;
      best_missing = missing;
    }
  }
  // The hint first and a short list: the message is one line of at most 300 characters.
  std::string list;
  for (size_t i = 0; i < best_missing.size() && i < 3; ++i) list += (i ? ", " : "") + best_missing[i];
  if (best_missing.size() > 3) list += " and " + std::to_string(best_missing.size() - 3) + " more";
  fail({file}, "unknown rig: could not place " + std::to_string(best_missing.size()) +
                   " of the 21 joints; write a joint map (docs/joint-maps.md) and pass it as " + option_label("load.joint_map") +
                   " (closest built-in rig '" + best->name + "' lacks " + list + ")");
}

double guess_metres_per_unit(const Skeleton& s, const RigMap& rig) {
  if (rig.metres_per_unit > 0) return rig.metres_per_unit;
  Clip rest;
  rest.skeleton = s;
  rest.add_rest_frame();
  JointMotion m = extract_joints(rest, rig);
  double leg = glm::length(m.at(0, kLHip) - m.at(0, kLKnee)) + glm::length(m.at(0, kLKnee) - m.at(0, kLAnkle));
  if (!(leg > 0)) return 1.0;
  const double candidates[] = {1.0, 0.01, 0.001, 0.0254, 0.0254 / 0.45};
  double best = 1.0, best_err = 1e30;
  for (double c : candidates) {
    double err = std::abs(std::log(leg * c / 0.85));
    if (err < best_err) {
      best_err = err;
      best = c;
    }
  }
  return best;
}

JointMotion extract_joints(const Clip& clip, const RigMap& rig) {
  const Skeleton& s = clip.skeleton;
  std::array<std::pair<int, bool>, kJoints> src;
  for (int j = 0; j < kJoints; ++j) {
    src[j] = resolve(s, rig.sources[j]);
    if (src[j].first < 0) fail({clip.source}, "rig '" + rig.name + "' names joint '" + rig.sources[j] + "' that the skeleton lacks");
  }
  // For ":end" sources: the first child, else the End Site.
  std::array<int, kJoints> end_child;
  for (int j = 0; j < kJoints; ++j) {
    end_child[j] = -1;
    if (src[j].second) {
      auto kids = s.children(src[j].first);
      if (!kids.empty()) end_child[j] = kids[0];
    }
  }
  JointMotion out;
  out.name = clip.name;
  out.source = clip.source;
  out.fps = clip.fps;
  out.positions.resize(size_t(clip.frames()) * kJoints);
  std::vector<Vec3> pos;
  std::vector<Quat> glob;
  for (int f = 0; f < clip.frames(); ++f) {
    forward_kinematics(clip, f, pos, &glob);
    for (int j = 0; j < kJoints; ++j) {
      int k = src[j].first;
      if (!src[j].second)
        out.at(f, j) = pos[k];
      else if (end_child[j] >= 0)
        out.at(f, j) = pos[end_child[j]];
      else if (glm::length(s.end_sites[k]) > 0 || s.parents[k] < 0)
        out.at(f, j) = pos[k] + glob[k] * s.end_sites[k];
      else  // an End Site without length: the bone before it, continued
        out.at(f, j) = pos[k] + (pos[k] - pos[s.parents[k]]) * kTipOfParentBone;
    }
  }
  return out;
}

}  // namespace strider
