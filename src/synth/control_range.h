// The control a model was trained on: the range of forward speed, sideways
// speed and turn rate over its training clips (0.5th to 99.5th percentile,
// so a few glitch frames do not widen it), for warnings on control scripts
// that ask for more.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "control/control_signal.h"
#include "synth/dataset.h"

namespace strider {

ControlRange control_range_of(const std::vector<DatasetClip>& clips, const std::vector<int>& ids, double tail = 0.005);

// The training range of a weights file, from the data folder and training
// subjects its info records. False (with the reason in `why`) when the file
// records none or the data is not here.
bool trained_control_range(const std::filesystem::path& weights, const DatasetOptions& options, ControlRange& range,
                           std::string& why);

}  // namespace strider
