#include "shot/eval_report.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "compose/plot.h"
#include "core/error.h"
#include "core/files.h"
#include "core/text.h"
#include "motion/features.h"
#include "synth/model_registry.h"

namespace strider {

namespace {

std::string fmt(double v, const char* f = "%.3f") { return format_number(v, f); }

std::string model_label(const ModelEval& m) {
  const ModelKind* k = find_model_kind(m.kind);
  const std::string kind = k ? k->label : m.kind;
  return m.name == m.kind ? kind : kind + " (" + m.name + ")";
}

const char* kCsvHeader =
    "model,kind,mpjpe_cm,mae_cm,rmse_cm,mae_norm,rmse_norm,msd_cm2,mac_cm,accel_cm,skate_cm_s,skate_ratio,skate_ratio_gmd,ms_per_window\n";

std::string csv_row(const std::string& name, const std::string& kind, const MotionMetrics& m, double ms) {
  auto err = [&](double v) { return m.has_reference ? fmt(v, "%.5g") : std::string(); };
  return name + "," + kind + "," + err(m.mpjpe_cm) + "," + err(m.mae_cm) + "," + err(m.rmse_cm) + "," + err(m.mae_norm) + "," +
         err(m.rmse_norm) + "," + fmt(m.msd_cm2, "%.5g") + "," + err(m.mac_cm) + "," + fmt(m.accel_cm, "%.5g") + "," +
         fmt(m.skate_cm_s, "%.5g") + "," + fmt(m.skate_ratio, "%.5g") + "," + fmt(m.skate_ratio_gmd, "%.5g") + "," + (ms > 0 ? fmt(ms, "%.3f") : "") + "\n";
}

std::vector<float> transpose_errors(const MatrixF& e) {  // (T × 21) → rows = joints
  std::vector<float> v(size_t(e.size()));
  for (Eigen::Index t = 0; t < e.rows(); ++t)
    for (Eigen::Index j = 0; j < e.cols(); ++j) v[size_t(j * e.rows() + t)] = e(t, j);
  return v;
}

// Train and validation loss per epoch from the CSV log beside a weights file
// (NAME.csv); empty when there is none.
std::vector<std::array<double, 2>> read_training_log(const std::filesystem::path& weights) {
  std::filesystem::path csv = weights;
  csv.replace_extension(".csv");
  std::vector<std::array<double, 2>> rows;
  std::error_code ec;
  if (!std::filesystem::exists(csv, ec)) return rows;
  LineReader lines(read_file(csv), csv.string());
  std::string_view line;
  lines.next(line);  // header
  while (lines.next(line)) {
    auto cols = split_tokens(line, true);
    if (cols.size() < 3) continue;
    rows.push_back({parse_double(cols[1], lines.where("train_loss")), parse_double(cols[2], lines.where("validation_loss"))});
  }
  return rows;
}

}  // namespace

std::string metrics_csv(const std::vector<ModelEval>& models, const MotionMetrics& truth) {
  std::string csv = kCsvHeader + csv_row("ground_truth", "truth", truth, 0);
  for (auto& m : models) csv += csv_row(m.name, m.kind, m.metrics, m.ms_per_window);
  return csv;
}

std::string metrics_markdown(const EvalData& data, const std::vector<ModelEval>& models) {
  MotionMetrics truth = reference_metrics(data.windows);
  std::string md = "Reconstruction of " + std::to_string(data.windows.count()) + " windows of 240 frames (" +
                   std::to_string(data.clips.size()) + " clips read; " + data.description + ").\n\n";
  md += "| model | MPJPE cm | MAE cm | RMSE cm | MAE norm | RMSE norm | MSD cm² | MAC cm/f² | accel cm/f² | skate cm/s | skate ratio | GMD skate ratio |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto row = [&](const std::string& label, const MotionMetrics& m) {
    auto err = [&](double v) { return m.has_reference ? fmt(v) : std::string("–"); };
    md += "| " + label + " | " + err(m.mpjpe_cm) + " | " + err(m.mae_cm) + " | " + err(m.rmse_cm) + " | " + err(m.mae_norm) + " | " +
          err(m.rmse_norm) + " | " + fmt(m.msd_cm2) + " | " + err(m.mac_cm) + " | " + fmt(m.accel_cm) + " | " + fmt(m.skate_cm_s, "%.2f") +
          " | " + fmt(m.skate_ratio) + " | " + fmt(m.skate_ratio_gmd) + " |\n";
  };
  row("ground truth", truth);
  for (auto& m : models) row(model_label(m), m.metrics);
  return md;
}

EvalReport write_eval_report(const EvalData& data, const std::vector<ModelEval>& models, const std::filesystem::path& out_dir,
                             int figure_window) {
  ensure_directory(out_dir);
  EvalReport r;
  r.markdown = metrics_markdown(data, models);
  write_file_atomic(out_dir / "eval.md", r.markdown);
  write_file_atomic(out_dir / "eval.csv", metrics_csv(models, reference_metrics(data.windows)));
  r.files = {out_dir / "eval.md", out_dir / "eval.csv"};
  if (models.empty()) return r;

  const int length = data.windows.length, count = data.windows.count();
  // Default: the middle one of the windows that hold no padding.
  std::vector<int> full;
  for (int i = 0; i < count; ++i)
    if (data.windows.valid[size_t(i)] == length) full.push_back(i);
  int w = figure_window >= 0 ? figure_window : full.empty() ? count / 2 : full[full.size() / 2];
  if (w >= count) fail(Where{"", 0, "eval.figure_window"}, "expected a window below " + std::to_string(count));
  const DatasetClip& clip = data.clips[size_t(data.windows.clip[size_t(w)])];
  std::string where = clip.name + ", frames " + std::to_string(data.windows.start[size_t(w)]) + "-" +
                      std::to_string(data.windows.start[size_t(w)] + length - 1);
  MatrixF truth = data.windows.data.middleRows(Eigen::Index(w) * length, length);

  std::vector<MatrixF> errors;
  float shared_max = 0;
  for (auto& m : models) {
    errors.push_back(joint_errors_cm(truth, m.reconstruction.middleRows(Eigen::Index(w) * length, length)));
    shared_max = std::max(shared_max, errors.back().maxCoeff());
  }
  HeatmapSpec spec;
  spec.x_label = "time (s)";
  spec.colour_label = "error cm";
  spec.x_scale = 1.0 / 60;
  for (auto* name : kJointNames) spec.row_labels.push_back(name);
  std::vector<Picture> maps;
  for (size_t i = 0; i < models.size(); ++i) {
    spec.title = model_label(models[i]) + ": joint error over time, " + where + " (shared scale)";
    spec.vmin = 0;
    spec.vmax = shared_max;
    maps.push_back(heatmap(transpose_errors(errors[i]), kJoints, length, spec));
  }
  for (size_t i = 0; i < models.size(); ++i) {
    const ModelKind* k = find_model_kind(models[i].kind);
    if (!k || k->baseline) continue;  // the proposed models again, each on its own scale
    spec.title = model_label(models[i]) + ": its own scale";
    spec.vmax = std::max(1e-3f, errors[i].maxCoeff());
    maps.push_back(heatmap(transpose_errors(errors[i]), kJoints, length, spec));
  }
  write_picture(out_dir / "mpjpe_heatmap.png", stack_vertically(maps));
  r.files.push_back(out_dir / "mpjpe_heatmap.png");

  const uint8_t palette[4][3] = {{30, 30, 30}, {214, 96, 40}, {40, 110, 200}, {60, 160, 80}};
  std::vector<Series> series;
  auto spine_height = [&](const MatrixF& x) {
    std::vector<double> y(static_cast<size_t>(length));
    for (int t = 0; t < length; ++t) y[size_t(t)] = double(x(t, 4 + 3 * kSpine)) * 100.0;
    return y;
  };
  series.push_back({"ground truth", spine_height(truth), {palette[0][0], palette[0][1], palette[0][2]}});
  for (size_t i = 0; i < models.size(); ++i) {
    const uint8_t* c = palette[1 + i % 3];
    series.push_back(
        {model_label(models[i]), spine_height(models[i].reconstruction.middleRows(Eigen::Index(w) * length, length)), {c[0], c[1], c[2]}});
  }
  LinePlotSpec ls;
  ls.title = "Spine joint height above the ground, " + where;
  ls.x_label = "time (s)";
  ls.y_label = "cm";
  ls.x_scale = 1.0 / 60;
  write_picture(out_dir / "spine_height.png", line_plot(series, ls));
  r.files.push_back(out_dir / "spine_height.png");

  // Training curves, when the models' CSV logs are beside their weights.
  std::vector<Series> curves;
  for (size_t i = 0; i < models.size(); ++i) {
    auto log = read_training_log(models[i].path);
    if (log.empty()) continue;
    const uint8_t* c = palette[1 + i % 3];
    Series train{model_label(models[i]) + " train", {}, {uint8_t(c[0] / 2 + 127), uint8_t(c[1] / 2 + 127), uint8_t(c[2] / 2 + 127)}};
    Series val{model_label(models[i]) + " validation", {}, {c[0], c[1], c[2]}};
    for (auto& row : log) {
      train.y.push_back(std::log10(std::max(1e-9, row[0])));
      val.y.push_back(std::log10(std::max(1e-9, row[1])));
    }
    curves.push_back(val);
    curves.push_back(train);
  }
  if (!curves.empty()) {
    LinePlotSpec cs;
    cs.title = "Reconstruction loss per epoch (normalized MSE)";
    cs.x_label = "epoch";
    cs.y_label = "log10 loss";
    cs.x_scale = 1;
    write_picture(out_dir / "training_curves.png", line_plot(curves, cs));
    r.files.push_back(out_dir / "training_curves.png");
  }
  return r;
}

}  // namespace strider
