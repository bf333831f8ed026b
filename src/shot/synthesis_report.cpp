#include "shot/synthesis_report.h"

#include <algorithm>
#include <cstdio>

#include "compose/picture.h"
#include "compose/plot.h"
#include "core/error.h"
#include "core/files.h"
#include "core/text.h"
#include "shot/content_report.h"
#include "synth/footstep_net.h"

namespace strider {

namespace {

std::string fmt(double v, const char* f = "%.3f") { return format_number(v, f); }

// The metric columns both CSVs share, and their values; ground truth leaves
// the error columns empty (they are zero by definition).
constexpr const char* kMetricColumns =
    "mpjpe_cm,msd_cm2,mac_cm,accel_cm,skate_cm_s,skate_ratio,skate_ratio_gmd,feet_down,sideways_rmse_cm_s,forward_rmse_cm_s,"
    "turn_rmse_deg_s";
std::string metric_fields(const MotionMetrics& m, const ControlFollowing& c, bool reference) {
  auto v = [&](double x) { return reference ? std::string("") : fmt(x, "%.6g"); };
  return v(m.mpjpe_cm) + "," + fmt(m.msd_cm2, "%.6g") + "," + v(m.mac_cm) + "," + fmt(m.accel_cm, "%.6g") + "," +
         fmt(m.skate_cm_s, "%.6g") + "," + fmt(m.skate_ratio, "%.6g") + "," + fmt(m.skate_ratio_gmd, "%.6g") + "," + fmt(m.feet_down, "%.6g") + "," + v(c.sideways_cm_s) + "," + v(c.forward_cm_s) +
         "," + v(c.turn_deg_s);
}

const std::array<uint8_t, 3> kPalette[] = {{20, 20, 20}, {214, 39, 40}, {31, 119, 180}, {44, 160, 44}, {148, 103, 189}};

}  // namespace

std::string synthesis_markdown(const std::vector<DatasetClip>& clips, const SynthesisEval& truth,
                               const std::vector<SynthesisEval>& evals) {
  long frames = 0;
  for (auto& c : clips) frames += c.features.frames();
  std::string md = "Control → motion on " + std::to_string(clips.size()) + " held-out clips (" + std::to_string(frames) +
                   " frames, " + fmt(frames / 60.0, "%.0f") +
                   " s): each clip's own control replayed through each synthesizer, scored against the clip.\n\n";
  md += "| synthesizer | MPJPE cm | MSD cm² | MAC cm/f² | accel cm/f² | skate cm/s | skate ratio | GMD skate ratio | feet down | sideways "
        "RMSE cm/s | forward RMSE cm/s | turn RMSE deg/s | seam accel ratio | seam MSD ratio | ms per 10 s |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto row = [&](const SynthesisEval& e, bool reference) {
    auto err = [&](double v, const char* f = "%.2f") { return reference ? std::string("–") : fmt(v, f); };
    auto seam = [&](double v) { return e.has_seams && v > 0 ? fmt(v) : std::string("–"); };
    md += "| " + e.label + " | " + err(e.motion.mpjpe_cm) + " | " + fmt(e.motion.msd_cm2) + " | " + err(e.motion.mac_cm, "%.3f") +
          " | " + fmt(e.motion.accel_cm) + " | " + fmt(e.motion.skate_cm_s, "%.2f") + " | " + fmt(e.motion.skate_ratio) + " | " +
          fmt(e.motion.skate_ratio_gmd) + " | " + fmt(e.motion.feet_down) + " | " + err(e.control.sideways_cm_s, "%.1f") + " | " + err(e.control.forward_cm_s, "%.1f") + " | " +
          err(e.control.turn_deg_s, "%.1f") + " | " + seam(e.seams.accel) + " | " + seam(e.seams.msd) + " | " +
          err(e.ms_per_10s, "%.1f") + " |\n";
  };
  row(truth, true);
  for (auto& e : evals) row(e, false);
  md += worst_clips_markdown(evals, 3);
  md += "\nSeam ratios: the mean root-local joint acceleration (and squared frame-to-frame displacement) over the "
        "frames where two decoder windows mix, divided by the same frames synthesized with the window grid shifted by "
        "half a hop (where they lie inside windows), both ways round, in one long synthesis from all the clips' "
        "controls in a row; 1 means no seam shows. Feet down is the share of heel and toe frames below 5 cm, where skating is measured: feet that hover "
        "escape the skate ratio, and a share far below ground truth's shows it. The GMD skate ratio is the figure GMD, OmniControl and MotionLCM publish (toes only, 20 fps, a 5-pair mean, over all frames; docs/models.md, Two skate ratios). Control RMSE re-derives the root from the synthesized joints "
        "(hips projection and smoothed facing, as for mocap); ground truth's is zero by construction. Foot locking "
        "moves only the legs, so it leaves the control columns as they are.\n";
  return md;
}

std::string synthesis_csv(const SynthesisEval& truth, const std::vector<SynthesisEval>& evals) {
  std::string csv = "synthesizer," + std::string(kMetricColumns) + ",seam_accel_ratio,seam_msd_ratio,ms_per_10s\n";
  auto row = [&](const SynthesisEval& e, bool reference) {
    csv += e.name + "," + metric_fields(e.motion, e.control, reference) + "," +
           (e.has_seams ? fmt(e.seams.accel, "%.6g") : "") + "," + (e.has_seams ? fmt(e.seams.msd, "%.6g") : "") + "," +
           (reference ? std::string("") : fmt(e.ms_per_10s, "%.6g")) + "\n";
  };
  row(truth, true);
  for (auto& e : evals) row(e, false);
  return csv;
}

std::string worst_clips_markdown(const std::vector<SynthesisEval>& evals, int count) {
  std::string md = "\nWorst clips by MPJPE (every clip and metric: synthesis_clips.csv):\n\n";
  bool any = false;
  for (auto& e : evals) {
    std::vector<const ClipScore*> order;
    for (auto& c : e.per_clip) order.push_back(&c);
    std::sort(order.begin(), order.end(), [](auto* a, auto* b) { return a->motion.mpjpe_cm > b->motion.mpjpe_cm; });
    if (order.empty()) continue;
    any = true;
    md += "- " + e.label + ":";
    for (size_t i = 0; i < order.size() && int(i) < count; ++i)
      md += std::string(i ? "," : "") + " " + order[i]->clip + " (" + fmt(order[i]->motion.mpjpe_cm, "%.1f") + " cm, skate ratio " +
            fmt(order[i]->motion.skate_ratio, "%.2f") + ", feet down " + fmt(order[i]->motion.feet_down, "%.2f") + ", sideways " + fmt(order[i]->control.sideways_cm_s, "%.0f") + " cm/s)";
    md += "\n";
  }
  return any ? md : "";
}

std::string synthesis_clips_csv(const SynthesisEval& truth, const std::vector<SynthesisEval>& evals) {
  std::string csv = "clip,content,synthesizer," + std::string(kMetricColumns) + "\n";
  auto rows = [&](const SynthesisEval& e, bool reference) {
    for (auto& c : e.per_clip)
      csv += csv_field(c.clip) + "," + c.content + "," + e.name + "," + metric_fields(c.motion, c.control, reference) + "\n";
  };
  rows(truth, true);
  for (auto& e : evals) rows(e, false);
  return csv;
}

SynthesisReport write_synthesis_report(const std::vector<DatasetClip>& clips, const SynthesisEval& truth,
                                       const std::vector<SynthesisEval>& evals, const std::filesystem::path& out_dir,
                                       int figure_clip) {
  ensure_directory(out_dir);
  SynthesisReport r;
  const ContentTables by_content = content_tables(clips, truth, evals);
  r.markdown = synthesis_markdown(clips, truth, evals) + by_content.markdown;
  write_file_atomic(out_dir / "synthesis.md", r.markdown);
  write_file_atomic(out_dir / "synthesis.csv", synthesis_csv(truth, evals));
  write_file_atomic(out_dir / "synthesis_clips.csv", synthesis_clips_csv(truth, evals));
  r.files = {out_dir / "synthesis.md", out_dir / "synthesis.csv", out_dir / "synthesis_clips.csv"};
  if (!by_content.csv.empty()) {
    write_file_atomic(out_dir / "synthesis_content.csv", by_content.csv);
    r.files.push_back(out_dir / "synthesis_content.csv");
  }
  if (clips.empty() || evals.empty()) return r;
  int c = figure_clip;
  if (c < 0) {
    c = 0;
    for (size_t i = 0; i < clips.size(); ++i)
      if (clips[i].features.frames() > clips[size_t(c)].features.frames()) c = int(i);
  }
  if (c >= int(clips.size())) fail(Where{"", 0, "report.figure_clip"}, "expected a clip index below " + std::to_string(clips.size()));

  // Requested (the clip's control) vs achieved, one plot per channel.
  const char* names[3] = {"sideways speed", "forward speed", "turn rate"};
  const char* units[3] = {"m/s", "m/s", "deg/s"};
  const double scale[3] = {60.0, 60.0, 60.0 * 180.0 / 3.14159265358979323846};
  MatrixF requested = control_rows(clips[size_t(c)].features);
  // Foot locking leaves the hips and shoulders, so the achieved control, as
  // it is: the figure shows each synthesizer once.
  std::vector<const SynthesisEval*> shown;
  for (auto& e : evals)
    if (e.name.find("+lock") == std::string::npos) shown.push_back(&e);
  std::vector<MatrixF> achieved;
  for (auto* e : shown) achieved.push_back(achieved_control(e->clips[size_t(c)]));
  std::vector<Picture> plots;
  for (int k = 0; k < 3; ++k) {
    std::vector<Series> series;
    auto column = [&](const MatrixF& m) {
      std::vector<double> y(size_t(m.rows()));
      for (Eigen::Index t = 0; t < m.rows(); ++t) y[size_t(t)] = double(m(t, k)) * scale[k];
      return y;
    };
    series.push_back({"requested", column(requested), kPalette[0]});
    for (size_t i = 0; i < shown.size(); ++i) series.push_back({shown[i]->label, column(achieved[i]), kPalette[1 + i % 4]});
    LinePlotSpec spec;
    spec.title = std::string(names[k]) + ": requested (" + clips[size_t(c)].name + ") and achieved";
    spec.x_label = "time (s)";
    spec.y_label = units[k];
    spec.x_scale = 1.0 / 60;
    spec.height = 300;
    plots.push_back(line_plot(series, spec));
  }
  write_picture(out_dir / "synthesis_control.png", stack_vertically(plots));
  r.files.push_back(out_dir / "synthesis_control.png");
  return r;
}

}  // namespace strider
