#include "synth/motion_content.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "motion/replay_control.h"

namespace strider {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

const std::vector<std::string>& content_groups() {
  static const std::vector<std::string> kGroups = {"walk", "turn", "sidestep", "backward", "run", "other"};
  return kGroups;
}

std::string content_group_of_name(const std::string& content) {
  // Bandai Namco's contents (../shared/mocap/bandai/README.md), and the plain words.
  static const std::map<std::string, std::string> kNames = {
      {"walk", "walk"},         {"walk-turn-left", "turn"}, {"walk-turn-right", "turn"}, {"turn", "turn"},
      {"walk-left", "sidestep"}, {"walk-right", "sidestep"}, {"sidestep", "sidestep"},  {"walk-back", "backward"},
      {"backward", "backward"},  {"run", "run"},              {"dash", "run"},            {"jog", "run"}};
  auto it = kNames.find(content);
  return it == kNames.end() ? "" : it->second;
}

std::string content_group(const DatasetClip& clip) {
  if (const std::string named = content_group_of_name(clip.content); !named.empty()) return named;
  const ControlSignal s = control_of_features(clip.features);
  std::vector<double> side, forward, turn;
  for (const ControlFrame& f : s.frames) side.push_back(f.sideways), forward.push_back(f.forward), turn.push_back(std::abs(f.turn));
  const double fwd = median(forward), sw = median(side);
  double mean_turn = 0;
  for (double t : turn) mean_turn += t / double(std::max<size_t>(1, turn.size()));
  if (fwd < -0.3) return "backward";
  if (std::abs(sw) > 0.4 && std::abs(sw) > std::abs(fwd)) return "sidestep";
  if (fwd > 2.0) return "run";
  if (mean_turn > 30) return "turn";
  if (fwd > 0.3) return "walk";
  return "other";
}

}  // namespace strider
