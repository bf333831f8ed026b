// One `strider train` run end to end: read the clips, split by subject,
// window, normalize, train, and write the self-describing weights file.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "synth/dataset.h"
#include "synth/train.h"

namespace strider {

struct TrainingRun {
  std::filesystem::path data;
  DatasetOptions data_options;
  Split split;
  TrainOptions train;
  std::string command;  // the command line, recorded in the weights file
};

TrainResult run_training(const TrainingRun& run);

// The clip indices of `clips` whose subject has the given role.
std::vector<int> clips_with_role(const std::vector<DatasetClip>& clips, const Split& split, const std::string& role);

// What a weights file records of its data, for every network kind: per role
// (train, validation, test) the clip count ("clips"), the subjects
// ("subjects") and each clip's path under `data` ("clip_list"), so a later
// reader knows the exact set though the shared folder grows
// (`strider model info FILE` prints it).
nlohmann::json describe_split(const std::vector<DatasetClip>& clips, const Split& split, const std::filesystem::path& data);

}  // namespace strider
