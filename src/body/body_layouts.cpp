#include "body/body_layouts.h"

#include <array>

namespace strider {

namespace {

const std::array<int, 22> kBodyParents = {-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19};
const std::array<const char*, 22> kBodyNames = {
    "pelvis",  "l_hip",   "r_hip",  "spine1", "l_knee",   "r_knee",   "spine2",     "l_ankle",    "r_ankle", "spine3",  "l_foot",
    "r_foot",  "neck",    "l_collar", "r_collar", "head", "l_shoulder", "r_shoulder", "l_elbow", "r_elbow", "l_wrist", "r_wrist"};
constexpr int kSmplLWrist = 20, kSmplRWrist = 21, kSmplHead = 15;

BodyLayout body_part(BodyFamily family, const char* name) {
  BodyLayout l{family, name, {kBodyParents.begin(), kBodyParents.end()}, {kBodyNames.begin(), kBodyNames.end()}, {-1, -1}};
  return l;
}

void add(BodyLayout& l, const std::string& name, int parent) {
  l.parents.push_back(parent);
  l.names.push_back(name);
}

// MANO's 15 joints of one hand: three per finger, each finger's first on the wrist.
void add_hand(BodyLayout& l, const char* side, int wrist, int& middle1) {
  for (const char* finger : {"index", "middle", "pinky", "ring", "thumb"}) {
    int parent = wrist;
    for (int k = 1; k <= 3; ++k) {
      if (std::string(finger) == "middle" && k == 1) middle1 = l.joints();
      add(l, std::string(side) + finger + std::to_string(k), parent);
      parent = l.joints() - 1;
    }
  }
}

std::vector<BodyLayout> make_layouts() {
  BodyLayout smpl = body_part(BodyFamily::Smpl, "SMPL");
  add(smpl, "l_hand", kSmplLWrist);
  add(smpl, "r_hand", kSmplRWrist);
  smpl.hand[0] = 22, smpl.hand[1] = 23;

  BodyLayout smplh = body_part(BodyFamily::SmplH, "SMPL+H");
  add_hand(smplh, "l_", kSmplLWrist, smplh.hand[0]);
  add_hand(smplh, "r_", kSmplRWrist, smplh.hand[1]);

  BodyLayout smplx = body_part(BodyFamily::SmplX, "SMPL-X");
  add(smplx, "jaw", kSmplHead);
  add(smplx, "l_eye", kSmplHead);
  add(smplx, "r_eye", kSmplHead);
  add_hand(smplx, "l_", kSmplLWrist, smplx.hand[0]);
  add_hand(smplx, "r_", kSmplRWrist, smplx.hand[1]);
  return {smpl, smplh, smplx};
}

const std::vector<BodyLayout>& layouts() {
  static const std::vector<BodyLayout> all = make_layouts();
  return all;
}

}  // namespace

const BodyLayout& body_layout(BodyFamily family) {
  for (const BodyLayout& l : layouts())
    if (l.family == family) return l;
  return layouts().front();
}

const BodyLayout* body_layout_with_joints(int joints) {
  for (const BodyLayout& l : layouts())
    if (l.joints() == joints) return &l;
  return nullptr;
}

std::string body_layout_joint_counts() {
  std::string s;
  const auto& all = layouts();
  for (size_t i = 0; i < all.size(); ++i)
    s += (i == 0 ? "" : i + 1 == all.size() ? " or " : ", ") + std::to_string(all[i].joints()) + " (" + all[i].name + ")";
  return s;
}

std::vector<int> joints_by_name(const std::vector<std::string>& from, const BodyLayout& to) {
  std::vector<int> map(size_t(to.joints()), -1);
  for (int j = 0; j < to.joints(); ++j)
    for (size_t k = 0; k < from.size(); ++k)
      if (from[k] == to.names[size_t(j)]) map[size_t(j)] = int(k);
  return map;
}

}  // namespace strider
