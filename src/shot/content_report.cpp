#include "shot/content_report.h"

#include <algorithm>
#include <map>
#include <set>

#include "core/text.h"
#include "synth/motion_content.h"

namespace strider {

namespace {

std::string fmt(double v, const char* f = "%.3f") { return format_number(v, f); }

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// "12 clips: cmu 4, bandai 8" (a folder's clips have no source name).
std::string sources_of(const std::vector<DatasetClip>& clips, const std::vector<int>& which) {
  std::map<std::string, int> count;
  for (int i : which) ++count[clips[size_t(i)].source.empty() ? "folder" : clips[size_t(i)].source];
  std::string s = std::to_string(which.size()) + (which.size() == 1 ? " clip" : " clips");
  if (count.size() > 1 || count.begin()->first != "folder") {
    std::string parts;
    for (const auto& [name, n] : count) parts += (parts.empty() ? "" : ", ") + name + " " + std::to_string(n);
    s += ": " + parts;
  }
  return s;
}

}  // namespace

ContentTables content_tables(const std::vector<DatasetClip>& clips, const SynthesisEval& truth,
                             const std::vector<SynthesisEval>& evals) {
  std::map<std::string, std::vector<int>> groups;
  for (size_t i = 0; i < clips.size(); ++i) groups[content_group(clips[i])].push_back(int(i));
  ContentTables t;
  if (groups.empty()) return t;
  const Normalization unit{std::vector<float>(kFeatures, 0.f), std::vector<float>(kFeatures, 1.f)};
  t.markdown =
      "\nBy kind of motion (synth/motion_content.h: named by the source where it names the content, else from the clip's own "
      "control). Each group re-scores the same syntheses on its clips; the median clip's columns take each clip's own figure.\n\n"
      "| content | synthesizer | MPJPE cm | skate ratio | GMD skate ratio | feet down | sideways RMSE cm/s | forward RMSE cm/s | "
      "turn RMSE deg/s | median clip: skate ratio | median clip: turn RMSE deg/s |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n";
  t.csv = "content,clips,sources,synthesizer,mpjpe_cm,skate_ratio,skate_ratio_gmd,feet_down,sideways_rmse_cm_s,forward_rmse_cm_s,"
          "turn_rmse_deg_s,median_clip_skate_ratio,median_clip_turn_rmse_deg_s\n";
  for (const std::string& group : content_groups()) {
    auto it = groups.find(group);
    if (it == groups.end()) continue;
    const std::vector<int>& which = it->second;
    const std::string sources = sources_of(clips, which);
    std::vector<const SynthesisEval*> rows{&truth};
    for (const SynthesisEval& e : evals) rows.push_back(&e);
    bool first = true;
    for (const SynthesisEval* e : rows) {
      const bool reference = e->name == "truth";
      const SynthesisEval g = subset_of(*e, clips, which, unit);
      std::vector<double> skate, turn;
      for (const ClipScore& c : g.per_clip) skate.push_back(c.motion.skate_ratio), turn.push_back(c.control.turn_deg_s);
      auto err = [&](double v, const char* f = "%.1f") { return reference ? std::string("–") : fmt(v, f); };
      t.markdown += "| " + (first ? "**" + group + "** (" + sources + ")" : std::string()) + " | " + g.label + " | " +
                    err(g.motion.mpjpe_cm, "%.2f") + " | " + fmt(g.motion.skate_ratio) + " | " + fmt(g.motion.skate_ratio_gmd) + " | " +
                    fmt(g.motion.feet_down) + " | " + err(g.control.sideways_cm_s) + " | " + err(g.control.forward_cm_s) + " | " +
                    err(g.control.turn_deg_s) + " | " + fmt(median(skate)) + " | " + err(median(turn)) + " |\n";
      auto v = [&](double x) { return reference ? std::string() : fmt(x, "%.6g"); };
      t.csv += group + "," + std::to_string(which.size()) + "," + csv_field(sources) + "," + e->name + "," + v(g.motion.mpjpe_cm) + "," +
               fmt(g.motion.skate_ratio, "%.6g") + "," + fmt(g.motion.skate_ratio_gmd, "%.6g") + "," + fmt(g.motion.feet_down, "%.6g") +
               "," + v(g.control.sideways_cm_s) + "," + v(g.control.forward_cm_s) + "," + v(g.control.turn_deg_s) + "," +
               fmt(median(skate), "%.6g") + "," + v(median(turn)) + "\n";
      first = false;
    }
  }
  return t;
}

}  // namespace strider
