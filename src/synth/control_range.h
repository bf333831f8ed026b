// The control a model was trained on: the range of forward speed, sideways
// speed and turn rate over its training clips (0.5th to 99.5th percentile,
// so a few glitch frames do not widen it), for warnings on control scripts
// that ask for more.
#pragma once
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "control/control_signal.h"
#include "synth/dataset.h"

namespace strider {

ControlRange control_range_of(const std::vector<DatasetClip>& clips, const std::vector<int>& ids, double tail = 0.005);

// The training range of a weights file, from the data folder and training
// subjects its info records. False (with the reason in `why`) when the file
// records none or the data is not here.
// Reading the clips takes seconds (168 CMU clips: 1.7 s of a 2.8 s `strider
// synth`), so with a `cache` folder (core/files.h cache_directory) the range
// is kept there under a key of everything it follows from: this executable,
// the data folder's every file (path, size, modification time), the training
// subjects and the loading options. A change to any of them misses; a cache
// that cannot be read or written is passed over, never an error.
bool trained_control_range(const std::filesystem::path& weights, const DatasetOptions& options, ControlRange& range,
                           std::string& why, const std::filesystem::path& cache = {});

// The cache file trained_control_range keeps for these inputs under `cache`
// (for tests; it need not exist).
std::filesystem::path control_range_cache_file(const std::filesystem::path& cache, const std::filesystem::path& data,
                                               const std::set<std::string>& train, const DatasetOptions& options);

}  // namespace strider
