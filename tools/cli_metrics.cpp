#include "tools/cli_metrics.h"

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/files.h"
#include "core/log.h"
#include "core/text.h"
#include "shot/any_motion.h"
#include "synth/clip_metrics.h"
#include "tools/cli_flags.h"

namespace strider::cli {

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
      {"feet_down", "feet down", false, [](const ClipMetrics& m) { return m.motion.feet_down; }},
      {"penetration_cm", "penetration cm", false, [](const ClipMetrics& m) { return m.penetration_cm; }},
      {"float_cm", "float cm", false, [](const ClipMetrics& m) { return m.float_cm; }},
      {"sideways_rmse_cm_s", "sideways RMSE cm/s", true, [](const ClipMetrics& m) { return m.control.sideways_cm_s; }},
      {"forward_rmse_cm_s", "forward RMSE cm/s", true, [](const ClipMetrics& m) { return m.control.forward_cm_s; }},
      {"turn_rmse_deg_s", "turn RMSE deg/s", true, [](const ClipMetrics& m) { return m.control.turn_deg_s; }},
  };
  return kColumns;
}

struct Row {
  std::string name, path;
  ClipMetrics metrics;
};

std::string markdown(const std::vector<Row>& rows, bool with_truth) {
  std::string s = "| motion | frames |", rule = "|---|---|";
  for (const Column& c : columns())
    if (with_truth || !c.needs_truth) s += std::string(" ") + c.heading + " |", rule += "---|";
  s += "\n" + rule + "\n";
  for (const Row& r : rows) {
    s += "| " + r.name + " | " + std::to_string(r.metrics.frames) + " |";
    for (const Column& c : columns()) {
      if (!with_truth && c.needs_truth) continue;
      s += r.metrics.has_truth || !c.needs_truth ? " " + format_number(c.value(r.metrics), "%.3f") + " |" : " – |";
    }
    s += "\n";
  }
  return s;
}

std::string csv(const std::vector<Row>& rows) {
  std::string s = "motion,path,frames";
  for (const Column& c : columns()) s += std::string(",") + c.key;
  s += "\n";
  for (const Row& r : rows) {
    s += csv_field(r.name) + "," + csv_field(r.path) + "," + std::to_string(r.metrics.frames);
    for (const Column& c : columns()) s += "," + (r.metrics.has_truth || !c.needs_truth ? format_number(c.value(r.metrics), "%.6g") : "");
    s += "\n";
  }
  return s;
}

nlohmann::json json(const std::vector<Row>& rows, const std::string& truth, const std::string& align) {
  nlohmann::json j = {{"truth", truth.empty() ? nlohmann::json() : nlohmann::json(truth)}, {"align", align}, {"fps", 60}};
  j["motions"] = nlohmann::json::array();
  for (const Row& r : rows) {
    nlohmann::json m = {{"motion", r.name}, {"path", r.path}, {"frames", r.metrics.frames}};
    for (const Column& c : columns())
      if (r.metrics.has_truth || !c.needs_truth) m[c.key] = c.value(r.metrics);
    j["motions"].push_back(m);
  }
  return j;
}

}  // namespace

std::function<bool()> add_metrics_command(CLI::App& app) {
  struct Args {
    std::vector<std::string> motions;
    std::string truth, align = "root", out = "renders/metrics";
    LoadOptions load;
  };
  auto a = std::make_shared<Args>();
  auto* c = app.add_subcommand("metrics",
                               "score motion files with eval's metrics (MPJPE, MSD, MAC, skating, jerk, ground contact, control "
                               "following), alone or against --truth: Markdown, CSV, JSON");
  c->add_option("MOTION", a->motions, "motion files (.amc, .bvh, strider's .npz, AMASS .npz)")->required();
  c->add_option("--truth", a->truth, "ground-truth clip; without it only the truth-free metrics are reported");
  c->add_option("--align", a->align,
                "world MPJPE after: none (as placed), root (first root frame onto the truth's), procrustes (best yaw and "
                "ground shift over all frames)")
      ->default_val(a->align)
      ->check(CLI::IsMember({"none", "root", "procrustes"}));
  c->add_option("-o,--out", a->out, "output folder for metrics.md, metrics.csv and metrics.json")->default_val(a->out);
  add_clip_reading_options(c, a->load);
  return [a, c]() {
    if (!*c) return false;
    Alignment align = Alignment::root;
    parse_alignment(a->align, align);
    Features truth;
    const bool with_truth = !a->truth.empty();
    std::vector<Row> rows;
    if (with_truth) {
      truth = compute_features(load_any_motion(a->truth, a->load));
      rows.push_back({"truth: " + std::filesystem::path(a->truth).stem().string(), a->truth, clip_metrics(truth, nullptr)});
    }
    for (const std::string& path : a->motions) {
      Features f = compute_features(load_any_motion(path, a->load));
      if (with_truth && f.frames() != truth.frames())
        log_info(path + ": " + std::to_string(f.frames()) + " frames against the truth's " + std::to_string(truth.frames()) +
                 " (60 fps): scoring the first " + std::to_string(std::min(f.frames(), truth.frames())));
      rows.push_back({std::filesystem::path(path).stem().string(), path, clip_metrics(f, with_truth ? &truth : nullptr, align)});
    }
    const std::string md = markdown(rows, with_truth);
    std::printf("%s", md.c_str());
    std::fflush(stdout);
    std::filesystem::path out = a->out;
    ensure_directory(out);
    write_file_atomic(out / "metrics.md", md);
    write_file_atomic(out / "metrics.csv", csv(rows));
    write_file_atomic(out / "metrics.json", json(rows, a->truth, a->align).dump(2) + "\n");
    log_info("wrote " + (out / "metrics.md").string() + ", metrics.csv and metrics.json");
    return true;
  };
}

}  // namespace strider::cli
