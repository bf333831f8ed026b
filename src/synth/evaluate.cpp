#include "synth/evaluate.h"

#include <chrono>

#include "core/error.h"
#include "core/log.h"
#include "core/option_label.h"
#include "synth/time_reversal.h"
#include "synth/training_run.h"

namespace strider {

EvalData load_eval_data(const std::filesystem::path& dir, const DatasetOptions& options, const Split& split, bool all_clips) {
  EvalData d;
  d.clips = load_clips(dir, options);
  std::vector<int> ids;
  if (all_clips) {
    for (size_t i = 0; i < d.clips.size(); ++i) ids.push_back(int(i));
    d.description = "every clip in " + dir.string();
  } else {
    ids = clips_with_role(d.clips, split, "test");
    std::string subjects;
    for (auto& s : split.test) subjects += (subjects.empty() ? "" : ", ") + s;
    d.description = "test subjects " + subjects + " of " + dir.string();
    if (ids.empty())
      fail(Where{dir.string()}, "no clips of the test subjects (" + subjects + ") here; use " + option_label("eval.data") +
                                    " to evaluate every clip of a folder");
  }
  d.evaluated = ids;
  d.windows = make_windows(d.clips, ids);
  if (d.windows.count() == 0) fail(Where{dir.string()}, "no clip is long enough for a window (60 frames at least)");
  return d;
}

void keep_reversed_walks(EvalData& d) {
  std::vector<DatasetClip> evaluated;
  for (int i : d.evaluated) evaluated.push_back(d.clips[size_t(i)]);
  d.clips = reversed_walks(evaluated);
  d.evaluated.resize(d.clips.size());
  for (size_t i = 0; i < d.clips.size(); ++i) d.evaluated[i] = int(i);
  d.description = "the walks among " + d.description + ", played backwards";
  if (d.clips.empty()) fail(Where{"", 0, "--time-reverse"}, "no walk among the evaluated clips (median forward speed 0.3 to 2 m/s)");
  d.windows = make_windows(d.clips, d.evaluated);
}

ModelEval evaluate_model(const std::filesystem::path& weights, const WindowSet& windows) {
  ModelFile mf = load_model(weights);
  ModelEval e;
  e.path = weights;
  e.name = weights.stem().string();
  e.kind = mf.model->kind();
  MatrixF x = windows.data, y;
  mf.norm.apply(x);
  e.reconstruction.resize(x.rows(), x.cols());
  const int batch = 16, length = windows.length;
  auto start = std::chrono::steady_clock::now();
  for (int first = 0; first < windows.count(); first += batch) {
    int n = std::min(batch, windows.count() - first);
    MatrixF xb = x.middleRows(Eigen::Index(first) * length, Eigen::Index(n) * length);
    mf.model->reconstruct(xb, n, y);
    e.reconstruction.middleRows(Eigen::Index(first) * length, Eigen::Index(n) * length) = y;
  }
  e.ms_per_window = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / windows.count();
  mf.norm.invert(e.reconstruction);
  e.metrics = motion_metrics(windows, e.reconstruction, mf.norm);
  return e;
}

}  // namespace strider
