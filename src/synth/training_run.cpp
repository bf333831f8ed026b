#include "synth/training_run.h"

#include <set>

#include "core/error.h"
#include "core/log.h"
#include "core/parallel.h"
#include "synth/model_file.h"

namespace strider {

std::vector<int> clips_with_role(const std::vector<DatasetClip>& clips, const Split& split, const std::string& role) {
  std::vector<int> out;
  for (size_t i = 0; i < clips.size(); ++i)
    if (split.role(clips[i].subject) == role) out.push_back(int(i));
  return out;
}

TrainResult run_training(const TrainingRun& run) {
  std::vector<DatasetClip> clips = load_clips(run.data, run.data_options);
  std::vector<int> train_ids = clips_with_role(clips, run.split, "train");
  std::vector<int> val_ids = clips_with_role(clips, run.split, "validation");
  WindowSet train = make_windows(clips, train_ids);
  WindowSet val = make_windows(clips, val_ids);
  if (train.count() == 0) fail(Where{run.data.string()}, "no training clips after the split (every subject is in validation or test)");

  // Statistics over the training windows and their mirrors, so the
  // normalization is itself left/right symmetric.
  Normalization norm;
  {
    MatrixF both(train.data.rows() * 2, train.data.cols());
    both.topRows(train.data.rows()) = train.data;
    MatrixF m = train.data;
    mirror_features(m);
    both.bottomRows(train.data.rows()) = m;
    norm.fit(run.train.mirror ? both : train.data);
  }
  norm.apply(train.data);
  norm.apply(val.data);

  auto subjects = [&](const std::vector<int>& ids) {
    std::set<std::string> s;
    for (int i : ids) s.insert(clips[size_t(i)].subject);
    return std::vector<std::string>(s.begin(), s.end());
  };
  std::vector<int> test_ids = clips_with_role(clips, run.split, "test");
  // Each clip by its path under the data folder, so a later reader knows the exact set
  // (the shared folder grows; `strider model info FILE` prints it).
  auto clip_list = [&](const std::vector<int>& ids) {
    std::vector<std::string> out;
    for (int i : ids) out.push_back(std::filesystem::path(clips[size_t(i)].path).lexically_relative(run.data).generic_string());
    return out;
  };
  TrainOptions o = run.train;
  o.info = {{"data", run.data.string()},
            {"command", run.command},
            {"clips", {{"train", train_ids.size()}, {"validation", val_ids.size()}, {"test", test_ids.size()}}},
            {"windows", {{"train", train.count()}, {"validation", val.count()}, {"length", 240}, {"stride", 120}}},
            {"subjects", {{"train", subjects(train_ids)}, {"validation", subjects(val_ids)}, {"test", subjects(test_ids)}}},
            {"clip_list", {{"train", clip_list(train_ids)}, {"validation", clip_list(val_ids)}, {"test", clip_list(test_ids)}}},
            {"mirror", o.mirror},
            {"seed", o.seed},
            {"threads", thread_count()}};
  TrainResult r = train_autoencoder(o, train, val, norm);
  // Record the whole run in the best weights file.
  ModelFile best = load_model(o.out);
  best.info["training_seconds"] = r.seconds;
  best.info["epochs_run"] = r.epochs_run;
  best.info["windows_per_second"] = r.windows_per_second;
  save_model(o.out, *best.model, best.norm, best.info);
  return r;
}

}  // namespace strider
