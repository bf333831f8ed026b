#include "synth/control_range.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>

#include "core/log.h"
#include "core/safetensors.h"
#include "motion/replay_control.h"

namespace strider {

ControlRange control_range_of(const std::vector<DatasetClip>& clips, const std::vector<int>& ids, double tail) {
  std::vector<double> v[3];
  for (int i : ids) {
    ControlSignal s = control_of_features(clips[size_t(i)].features);
    for (const ControlFrame& f : s.frames) v[0].push_back(f.sideways), v[1].push_back(f.forward), v[2].push_back(f.turn);
  }
  ControlRange r;
  double* lo[3] = {&r.lo.sideways, &r.lo.forward, &r.lo.turn};
  double* hi[3] = {&r.hi.sideways, &r.hi.forward, &r.hi.turn};
  for (int k = 0; k < 3; ++k) {
    if (v[k].empty()) continue;
    std::sort(v[k].begin(), v[k].end());
    size_t n = v[k].size(), a = size_t(tail * double(n)), b = std::min(n - 1, size_t((1 - tail) * double(n)));
    *lo[k] = v[k][a];
    *hi[k] = v[k][b];
  }
  return r;
}

bool trained_control_range(const std::filesystem::path& weights, const DatasetOptions& options, ControlRange& range,
                           std::string& why) {
  SafeTensors st = read_safetensors(weights);
  nlohmann::json info;
  try {
    info = nlohmann::json::parse(st.metadata.count("info") ? st.metadata.at("info") : "{}");
  } catch (const nlohmann::json::exception&) {
    why = weights.string() + " has unreadable training info";
    return false;
  }
  if (!info.contains("data") || !info.contains("subjects") || !info["subjects"].contains("train")) {
    why = weights.string() + " records no training data";
    return false;
  }
  std::filesystem::path data = info["data"].get<std::string>();
  std::error_code ec;
  if (!std::filesystem::is_directory(data, ec)) {
    why = "its training data " + data.string() + " is not here";
    return false;
  }
  std::set<std::string> train;
  for (auto& s : info["subjects"]["train"]) train.insert(s.get<std::string>());
  bool quiet = is_quiet();
  set_quiet(true);
  std::vector<DatasetClip> clips = load_clips(data, options);
  set_quiet(quiet);
  std::vector<int> ids;
  for (size_t i = 0; i < clips.size(); ++i)
    if (train.count(clips[i].subject)) ids.push_back(int(i));
  if (ids.empty()) {
    why = "none of its training subjects are in " + data.string();
    return false;
  }
  range = control_range_of(clips, ids);
  return true;
}

}  // namespace strider
