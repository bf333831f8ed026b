// `strider eval` output: the Table 4.2-style metrics as Markdown (printed and
// written) and CSV (one row per model, one column per metric, units in the
// names), and the figures: per-joint MPJPE heatmaps over time (shared colour
// scale, and the TransformerAE on its own scale, thesis Fig. 4.3) and the
// spine joint's height, ground truth vs reconstructions (Fig. 4.1).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "synth/evaluate.h"

namespace strider {

struct EvalReport {
  std::string markdown;
  std::vector<std::filesystem::path> files;  // eval.md, eval.csv, figures
};

// `figure_window` picks the window the figures show (-1: the middle one of
// those without padding).
EvalReport write_eval_report(const EvalData& data, const std::vector<ModelEval>& models,
                             const std::filesystem::path& out_dir, int figure_window = -1);

std::string metrics_markdown(const EvalData& data, const std::vector<ModelEval>& models);
std::string metrics_csv(const std::vector<ModelEval>& models, const MotionMetrics& truth);

}  // namespace strider
