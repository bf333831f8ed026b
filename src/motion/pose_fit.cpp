#include "motion/pose_fit.h"

#include "motion/rig_map.h"

namespace strider {
namespace {

struct Node {
  const char* name;
  int parent;  // index into kNodes
  int joint;   // one of the 21, or -1 for a helper at its parent's position
  int aims;    // the 21-joint this node's rotation points at, -1: keeps identity
};

// Depth-first order, as a BVH writer emits and a reader reads back.
constexpr Node kNodes[] = {
    {"Hips", -1, kHips, -1},
    {"LHipJoint", 0, -1, kLHip},
    {"LeftUpLeg", 1, kLHip, kLKnee},
    {"LeftLeg", 2, kLKnee, kLAnkle},
    {"LeftFoot", 3, kLAnkle, kLToe},
    {"LeftToeBase", 4, kLToe, -1},
    {"RHipJoint", 0, -1, kRHip},
    {"RightUpLeg", 6, kRHip, kRKnee},
    {"RightLeg", 7, kRKnee, kRAnkle},
    {"RightFoot", 8, kRAnkle, kRToe},
    {"RightToeBase", 9, kRToe, -1},
    {"LowerBack", 0, -1, kLowerBack},
    {"Spine", 11, kLowerBack, kSpine},
    {"Spine1", 12, kSpine, kNeck},
    {"Neck1", 13, kNeck, kHead},
    {"Head", 14, kHead, -1},
    {"LeftShoulder", 14, -1, kLShoulder},
    {"LeftArm", 16, kLShoulder, kLElbow},
    {"LeftForeArm", 17, kLElbow, kLWrist},
    {"LeftHand", 18, kLWrist, kLHandTip},
    {"LeftHandIndex1", 19, kLHandTip, -1},
    {"RightShoulder", 14, -1, kRShoulder},
    {"RightArm", 21, kRShoulder, kRElbow},
    {"RightForeArm", 22, kRElbow, kRWrist},
    {"RightHand", 23, kRWrist, kRHandTip},
    {"RightHandIndex1", 24, kRHandTip, -1},
};
constexpr int kNodeCount = int(sizeof(kNodes) / sizeof(kNodes[0]));

// The pelvis frame: x = across the hips (left), y = up the spine, z = forward.
Quat pelvis_frame(const JointMotion& m, int f) {
  Vec3 x = glm::normalize(m.at(f, kLHip) - m.at(f, kRHip));
  Vec3 up = m.at(f, kLowerBack) - m.at(f, kHips);
  Vec3 y = up - glm::dot(up, x) * x;
  if (glm::length(y) < 1e-9) y = Vec3(0, 1, 0);
  y = glm::normalize(y);
  Vec3 z = glm::cross(x, y);
  return glm::normalize(glm::quat_cast(Mat3(x, y, z)));
}

// T-pose rest direction of the bone ending at `joint` (from its 21-parent).
Vec3 rest_direction(int joint) {
  switch (joint) {
    case kLKnee: case kLAnkle: case kRKnee: case kRAnkle: return {0, -1, 0};
    case kLToe: case kRToe: return glm::normalize(Vec3(0, -0.3, 1));
    case kLowerBack: case kSpine: case kNeck: case kHead: return {0, 1, 0};
    case kLShoulder: return glm::normalize(Vec3(1, -0.3, 0));
    case kRShoulder: return glm::normalize(Vec3(-1, -0.3, 0));
    case kLElbow: case kLWrist: case kLHandTip: return {1, 0, 0};
    case kRElbow: case kRWrist: case kRHandTip: return {-1, 0, 0};
    default: return {0, 1, 0};
  }
}

}  // namespace

Clip joints_to_clip(const JointMotion& m) {
  int n = m.frames();
  // Rest offsets: mean bone lengths; the hip offsets keep their mean shape in the pelvis frame.
  std::array<Vec3, kJoints> rest{};
  for (int j = 1; j < kJoints; ++j) {
    double len = 0;
    Vec3 local(0.0);
    for (int f = 0; f < n; ++f) {
      Vec3 d = m.at(f, j) - m.at(f, kParents[j]);
      len += glm::length(d);
      if (j == kLHip || j == kRHip) local += glm::inverse(pelvis_frame(m, f)) * d;
    }
    len /= std::max(n, 1);
    rest[j] = (j == kLHip || j == kRHip) ? local / double(std::max(n, 1)) : rest_direction(j) * len;
  }
  Clip clip;
  clip.name = m.name;
  clip.source = m.source;
  clip.fps = m.fps;
  Skeleton& s = clip.skeleton;
  for (const Node& node : kNodes) {
    // A node sits at its 21-joint; helpers sit on their parent (zero offset).
    Vec3 offset = node.joint >= 0 && node.joint != kHips ? rest[node.joint] : Vec3(0.0);
    int idx = s.add_joint(node.name, node.parent, offset);
    if (node.aims < 0 && node.joint != kHips) {
      s.has_end_site[idx] = true;
      s.end_sites[idx] = node.joint == kHead ? Vec3(0, 0.15, 0) : rest_direction(node.joint) * 0.05;
    }
  }
  std::vector<Quat> global(kNodeCount);
  std::vector<Vec3> placed(kNodeCount);  // where the skeleton puts each node this frame
  for (int f = 0; f < n; ++f) {
    clip.add_rest_frame();
    clip.translation(f, 0) = m.at(f, kHips);
    for (int i = 0; i < kNodeCount; ++i) {
      const Node& node = kNodes[i];
      Quat parent = node.parent >= 0 ? global[node.parent] : Quat(1, 0, 0, 0);
      placed[i] = i == 0 ? m.at(f, kHips) : placed[node.parent] + parent * s.offsets[size_t(i)];
      Quat g = parent;
      if (i == 0) {
        g = pelvis_frame(m, f);
      } else if (node.aims >= 0) {
        // Aimed from where the skeleton put this node, not from the source
        // joint: where the chain bends, a parent's miss is then mostly taken
        // back instead of handed down to every joint below it
        // (docs/synthesis.md: the ConvAE demo fell from 128.6 to 98.7 mm at most).
        Vec3 want = m.at(f, node.aims) - placed[i];
        Vec3 have = parent * rest[node.aims];
        if (glm::length(want) > 1e-9 && glm::length(have) > 1e-9)
          g = rotation_between(glm::normalize(have), glm::normalize(want)) * parent;
      }
      global[i] = g;
      clip.rotation(f, i) = glm::normalize(glm::inverse(parent) * g);
    }
  }
  return clip;
}

FitError fit_error(const Clip& clip, const JointMotion& m) {
  const RigMap& rig = detect_rig(clip.skeleton, clip.source);  // the MotionBuilder naming above
  JointMotion got = extract_joints(clip, rig);
  FitError e;
  for (size_t i = 0; i < got.positions.size(); ++i) {
    double d = glm::length(got.positions[i] - m.positions[i]);
    e.mean_m += d;
    e.max_m = std::max(e.max_m, d);
  }
  if (!got.positions.empty()) e.mean_m /= double(got.positions.size());
  return e;
}

}  // namespace strider
