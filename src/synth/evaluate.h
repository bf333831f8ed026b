// Reconstruction evaluation of trained autoencoders (thesis Table 4.2):
// every 240-frame window of the evaluation clips is encoded and decoded
// (inference mode, deterministic) and scored with the motion metrics.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "synth/dataset.h"
#include "synth/metrics.h"
#include "synth/model_file.h"

namespace strider {

struct EvalData {
  std::vector<DatasetClip> clips;
  std::vector<int> evaluated;  // indices into `clips` of the clips evaluated
  WindowSet windows;           // raw features (not normalized)
  std::string description;     // "test subjects 13, 49, 135 of DIR" or "every clip in DIR"
};

// The test-split clips of `dir` (all_clips = false) or every clip in it.
EvalData load_eval_data(const std::filesystem::path& dir, const DatasetOptions& options, const Split& split, bool all_clips);

struct ModelEval {
  std::string name, kind;  // file stem, its registry kind (synth/model_registry.h)
  std::filesystem::path path;
  MotionMetrics metrics;
  MatrixF reconstruction;  // raw features, like EvalData::windows.data
  double ms_per_window = 0;
};

// Backward walking (synth/time_reversal.h): the evaluated clips become the
// walks among them played backwards; the description says so.
void keep_reversed_walks(EvalData& data);

ModelEval evaluate_model(const std::filesystem::path& weights, const WindowSet& windows);

}  // namespace strider
