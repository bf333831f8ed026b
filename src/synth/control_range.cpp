#include "synth/control_range.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "core/error.h"
#include "core/files.h"
#include "core/hash.h"
#include "core/log.h"
#include "core/safetensors.h"
#include "motion/replay_control.h"
#include "synth/dataset_sources.h"

namespace strider {
namespace {

// Bump when what a range is computed from changes in a way the key below
// cannot see (it sees the executable, so a rebuild misses anyway).
constexpr const char* kCacheFormat = "strider control range, format 1";

std::string size_and_time(const std::filesystem::path& p) {
  std::error_code ec, ec2;
  const auto size = std::filesystem::file_size(p, ec);
  const auto time = std::filesystem::last_write_time(p, ec2);
  return (ec ? std::string("?") : std::to_string(size)) + " " + (ec2 ? std::string("?") : std::to_string(time.time_since_epoch().count()));
}

// Where the range stands in a cache file: [sideways, forward, turn] each.
nlohmann::json frame_json(const ControlFrame& f) { return nlohmann::json::array({f.sideways, f.forward, f.turn}); }
bool frame_from_json(const nlohmann::json& j, ControlFrame& f) {
  if (!j.is_array() || j.size() != 3) return false;
  for (const auto& v : j)
    if (!v.is_number() || !std::isfinite(v.get<double>())) return false;
  f = {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
  return true;
}

bool read_cached(const std::filesystem::path& file, ControlRange& range) {
  std::error_code ec;
  if (file.empty() || !std::filesystem::is_regular_file(file, ec)) return false;
  try {
    const nlohmann::json j = nlohmann::json::parse(read_file(file));
    ControlRange r;
    if (j.value("format", "") != kCacheFormat || !frame_from_json(j.at("lo"), r.lo) || !frame_from_json(j.at("hi"), r.hi)) return false;
    range = r;
    return true;
  } catch (const std::exception&) {  // unreadable or damaged: recompute, and the write below replaces it
    return false;
  }
}

void write_cached(const std::filesystem::path& file, const ControlRange& range) {
  if (file.empty()) return;
  try {
    const nlohmann::json j = {{"format", kCacheFormat}, {"lo", frame_json(range.lo)}, {"hi", frame_json(range.hi)}};
    write_file_atomic(file, j.dump(1) + "\n");
  } catch (const std::exception&) {  // a read-only home or a full disk: the range was computed, go on without keeping it
  }
}

}  // namespace

std::filesystem::path control_range_cache_file(const std::filesystem::path& cache, const std::filesystem::path& data,
                                               const std::set<std::string>& train, const DatasetOptions& options) {
  namespace fs = std::filesystem;
  Sha256 h;
  auto add = [&h](const std::string& s) {
    h.update(s);
    h.update(std::string_view("\n", 1));
  };
  add(kCacheFormat);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  add("executable " + exe.string() + " " + size_and_time(exe));
  add("data " + fs::weakly_canonical(data, ec).string());
  // A description's own text and every source folder's files are the inputs.
  std::vector<fs::path> folders{data};
  if (is_dataset_description(data)) {
    add("description " + read_file(data));
    folders.clear();
    for (const DataSource& s : read_dataset_description(data).sources) folders.push_back(s.folder);
  }
  for (const fs::path& folder : folders) {
    if (folders.front() != data) add("folder " + fs::weakly_canonical(folder, ec).string());
    std::vector<std::string> files;
    for (auto it = fs::recursive_directory_iterator(folder, fs::directory_options::skip_permission_denied, ec);
         !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
      if (it->is_regular_file(ec)) files.push_back(it->path().lexically_relative(folder).string() + " " + size_and_time(it->path()));
    std::sort(files.begin(), files.end());
    for (const std::string& f : files) add("file " + f);
  }
  for (const std::string& s : train) add("train " + s);
  for (const auto& [subject, asf] : options.skeleton_for_subject) add("skeleton " + subject + " " + asf);
  add(options.read_clip ? "reader: the caller's" : "reader: motion/load.h");
  add(options.skip_unreadable ? "skip unreadable" : "strict");
  return cache / "control-range" / (h.hex() + ".json");
}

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
                           std::string& why, const std::filesystem::path& cache) {
  const std::map<std::string, std::string> metadata = read_safetensors_metadata(weights);
  nlohmann::json info;
  try {
    info = nlohmann::json::parse(metadata.count("info") ? metadata.at("info") : "{}");
  } catch (const nlohmann::json::exception&) {
    why = weights.string() + " has unreadable training info";
    return false;
  }
  // Older files record no training data (no range, no warning); a header
  // that records it in the wrong form is a broken file, named with its key.
  if (!info.is_object() || !info.contains("data") || !info.contains("subjects") || !info["subjects"].is_object() ||
      !info["subjects"].contains("train")) {
    why = weights.string() + " records no training data";
    return false;
  }
  if (!info["data"].is_string()) fail(Where{weights.string(), 0, "__metadata__.info.data"}, "expected the training data's path (a string)");
  const nlohmann::json& listed = info["subjects"]["train"];
  if (!listed.is_array()) fail(Where{weights.string(), 0, "__metadata__.info.subjects.train"}, "expected an array of subject names");
  for (const auto& s : listed)
    if (!s.is_string()) fail(Where{weights.string(), 0, "__metadata__.info.subjects.train"}, "expected subject names (strings), found " + s.dump());
  std::filesystem::path data = info["data"].get<std::string>();
  std::error_code ec;
  if (is_dataset_description(data) ? !std::filesystem::is_regular_file(data, ec) : !std::filesystem::is_directory(data, ec)) {
    why = "its training data " + data.string() + " is not here";
    return false;
  }
  std::set<std::string> train;
  for (auto& s : info["subjects"]["train"]) train.insert(s.get<std::string>());
  const std::filesystem::path cached = cache.empty() ? cache : control_range_cache_file(cache, data, train, options);
  if (read_cached(cached, range)) return true;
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
  write_cached(cached, range);
  return true;
}

}  // namespace strider
