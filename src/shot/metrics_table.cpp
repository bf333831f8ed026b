#include "shot/metrics_table.h"

#include "core/files.h"
#include "core/text.h"

namespace strider {

namespace {

// One column of the report: its CSV/JSON key, its Markdown heading, whether
// it needs a truth, and how to read it.
struct Column {
  const char* key;
  const char* heading;
  bool needs_truth;
  double (*value)(const ClipMetrics&);
};

const std::vector<Column>& columns() {
  static const std::vector<Column> kColumns = {
      {"mpjpe_cm", "MPJPE cm", true, [](const ClipMetrics& m) { return m.motion.mpjpe_cm; }},
      {"world_mpjpe_cm", "world MPJPE cm", true, [](const ClipMetrics& m) { return m.world_mpjpe_cm; }},
      {"mae_cm", "MAE cm", true, [](const ClipMetrics& m) { return m.motion.mae_cm; }},
      {"rmse_cm", "RMSE cm", true, [](const ClipMetrics& m) { return m.motion.rmse_cm; }},
      {"msd_cm2", "MSD cm²", false, [](const ClipMetrics& m) { return m.motion.msd_cm2; }},
      {"mac_cm", "MAC cm/f²", true, [](const ClipMetrics& m) { return m.motion.mac_cm; }},
      {"accel_cm", "accel cm/f²", false, [](const ClipMetrics& m) { return m.motion.accel_cm; }},
      {"jerk_cm", "jerk cm/f³", false, [](const ClipMetrics& m) { return m.jerk_cm; }},
      {"skate_cm_s", "skate cm/s", false, [](const ClipMetrics& m) { return m.motion.skate_cm_s; }},
      {"skate_ratio", "skate ratio", false, [](const ClipMetrics& m) { return m.motion.skate_ratio; }},
      {"skate_ratio_gmd", "GMD skate ratio", false, [](const ClipMetrics& m) { return m.motion.skate_ratio_gmd; }},
      {"feet_down", "feet down", false, [](const ClipMetrics& m) { return m.motion.feet_down; }},
      {"penetration_cm", "penetration cm", false, [](const ClipMetrics& m) { return m.penetration_cm; }},
      {"float_cm", "float cm", false, [](const ClipMetrics& m) { return m.float_cm; }},
      {"sideways_rmse_cm_s", "sideways RMSE cm/s", true, [](const ClipMetrics& m) { return m.control.sideways_cm_s; }},
      {"forward_rmse_cm_s", "forward RMSE cm/s", true, [](const ClipMetrics& m) { return m.control.forward_cm_s; }},
      {"turn_rmse_deg_s", "turn RMSE deg/s", true, [](const ClipMetrics& m) { return m.control.turn_deg_s; }},
  };
  return kColumns;
}

}  // namespace

std::string metrics_markdown(const std::vector<MetricsRow>& rows, bool with_truth) {
  std::string s = "| motion | frames |", rule = "|---|---|";
  for (const Column& c : columns())
    if (with_truth || !c.needs_truth) s += std::string(" ") + c.heading + " |", rule += "---|";
  s += "\n" + rule + "\n";
  for (const MetricsRow& r : rows) {
    s += "| " + r.name + " | " + std::to_string(r.metrics.frames) + " |";
    for (const Column& c : columns()) {
      if (!with_truth && c.needs_truth) continue;
      s += r.metrics.has_truth || !c.needs_truth ? " " + format_number(c.value(r.metrics), "%.3f") + " |" : " – |";
    }
    s += "\n";
  }
  return s;
}

std::string metrics_csv(const std::vector<MetricsRow>& rows) {
  std::string s = "motion,path,frames";
  for (const Column& c : columns()) s += std::string(",") + c.key;
  s += "\n";
  for (const MetricsRow& r : rows) {
    s += csv_field(r.name) + "," + csv_field(r.path) + "," + std::to_string(r.metrics.frames);
    for (const Column& c : columns()) s += "," + (r.metrics.has_truth || !c.needs_truth ? format_number(c.value(r.metrics), "%.6g") : "");
    s += "\n";
  }
  return s;
}

nlohmann::json metrics_json(const std::vector<MetricsRow>& rows, const std::string& truth, const std::string& align) {
  nlohmann::json j = {{"truth", truth.empty() ? nlohmann::json() : nlohmann::json(truth)}, {"align", align}, {"fps", 60}};
  j["motions"] = nlohmann::json::array();
  for (const MetricsRow& r : rows) {
    nlohmann::json m = {{"motion", r.name}, {"path", r.path}, {"frames", r.metrics.frames}};
    for (const Column& c : columns())
      if (r.metrics.has_truth || !c.needs_truth) m[c.key] = c.value(r.metrics);
    j["motions"].push_back(m);
  }
  return j;
}

std::vector<std::filesystem::path> write_metrics_tables(const std::filesystem::path& dir, const std::vector<MetricsRow>& rows,
                                                        const std::string& truth, const std::string& align) {
  bool with_truth = false;
  for (const MetricsRow& r : rows) with_truth = with_truth || r.metrics.has_truth;
  ensure_directory(dir);
  write_file_atomic(dir / "metrics.md", metrics_markdown(rows, with_truth));
  write_file_atomic(dir / "metrics.csv", metrics_csv(rows));
  write_file_atomic(dir / "metrics.json", metrics_json(rows, truth, align).dump(2) + "\n");
  return {"metrics.md", "metrics.csv", "metrics.json"};
}

}  // namespace strider
