#include "synth/training_run.h"

#include <set>

#include "core/error.h"
#include "core/log.h"
#include "core/parallel.h"
#include "synth/dataset_sources.h"
#include "synth/model_file.h"

namespace strider {

std::vector<int> clips_with_role(const std::vector<DatasetClip>& clips, const Split& split, const std::string& role) {
  std::vector<int> out;
  for (size_t i = 0; i < clips.size(); ++i)
    if (split.role(clips[i].subject) == role) out.push_back(int(i));
  return out;
}

nlohmann::json describe_split(const std::vector<DatasetClip>& clips, const Split& split, const std::filesystem::path& data) {
  nlohmann::json counts, subjects, lists;
  for (const char* role : {"train", "validation", "test"}) {
    std::set<std::string> people;
    std::vector<std::string> paths;
    for (int i : clips_with_role(clips, split, role)) {
      people.insert(clips[size_t(i)].subject);
      paths.push_back(std::filesystem::path(clips[size_t(i)].path).lexically_relative(dataset_root(data)).generic_string());
    }
    counts[role] = paths.size();
    subjects[role] = std::vector<std::string>(people.begin(), people.end());
    lists[role] = paths;
  }
  return {{"clips", counts}, {"subjects", subjects}, {"clip_list", lists}};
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

  TrainOptions o = run.train;
  o.info = {{"data", run.data.string()},
            {"command", run.command},
            {"windows", {{"train", train.count()}, {"validation", val.count()}, {"length", 240}, {"stride", 120}}},
            {"mirror", o.mirror},
            {"seed", o.seed},
            {"threads", thread_count()}};
  o.info.update(describe_split(clips, run.split, run.data));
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
