// Training data for the motion models: every clip the foundation reads in a
// folder, as 60 fps features; a split by CMU subject; 240-frame windows with
// stride 120 (DESIGN.md "Windows"); per-channel normalization; mirroring.
#pragma once
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "motion/features.h"
#include "motion/load.h"
#include "nn/tensor.h"

namespace strider {

using MatrixF = nn::Matrix<float>;

struct DatasetClip {
  std::string name, subject;  // "16_15", "16"; from a dataset description "cmu:16" (synth/dataset_sources.h)
  std::filesystem::path path;
  Features features;
  std::string source, content;  // a description's source name and the clip's content ("walk-left"); else empty
};

struct DatasetOptions {
  // Subject → ASF (relative to the AMC's folder) for AMC files whose subject
  // has no ASF of its own (CMU subject 35 uses subject 09's bone set: {"35", "09.asf"}).
  std::map<std::string, std::string> skeleton_for_subject;
  bool skip_unreadable = true;  // warn and go on; false: the first error stops the load
  // Reads one clip (default: motion/load.h). Layers above synth/ put a wider
  // reader here: the CLI and shots pass shot/any_motion.h, so AMASS .npz
  // files (joints through the SMPL-style body, body/ sits above synth/) train
  // and evaluate like CMU clips.
  std::function<JointMotion(const std::filesystem::path&, const LoadOptions&)> read_clip;
};

// The subject id of a clip file name: "16_15.amc" → "16", "105_03.bvh" → "105";
// a name without '_' is its own subject.
std::string subject_of(const std::filesystem::path& path);

// Every .amc / .bvh / motion .npz under `data` (recursively), sorted by
// path; or, for a dataset description (.toml), every source's clips in turn.
std::vector<DatasetClip> load_clips(const std::filesystem::path& data, const DatasetOptions& options = {});

// Subjects per split. The default, for ../shared/mocap/cmu: test 09 and 35
// (runs and walks), validation 13 and 49 (jumps, hops, leaps); everything
// else trains (docs/models.md explains why).
struct Split {
  std::set<std::string> validation{"13", "49"}, test{"09", "35"};
  std::string role(const std::string& subject) const;  // "train" | "validation" | "test"
};

struct WindowSet {
  int length = 240;
  MatrixF data;                   // (windows · length, 73), window-major
  std::vector<int> clip, start;   // per window: index into the clip list, first frame
  std::vector<int> valid;         // per window: frames of real motion (the rest is padding)
  int count() const { return int(clip.size()); }
};

// Windows of `length` frames every `stride` frames; a clip shorter than one
// window, or the tail of a longer one, is padded by repeating its end pose
// (Holden 2016). Clips shorter than `min_frames` are skipped.
WindowSet make_windows(const std::vector<DatasetClip>& clips, const std::vector<int>& which, int length = 240,
                       int stride = 120, int min_frames = 60);

// A batch of `count` windows of `length` rows from window-major `src`: the
// windows order[first], order[first + 1], ... (any channel count).
void gather_windows(const MatrixF& src, int length, const std::vector<int>& order, size_t first, int count, MatrixF& batch);

// Left/right mirror of feature rows in place: joints swap sides and local x
// flips; sideways velocity and yaw rate change sign; contacts swap feet.
void mirror_features(MatrixF& rows);

// Per-channel mean and std over training rows (any channel count: the 73
// features, or a network's own inputs and outputs); std below 1e-4 keeps 1.
struct Normalization {
  std::vector<float> mean, std;
  void fit(const MatrixF& rows);
  void apply(MatrixF& rows) const;
  void invert(MatrixF& rows) const;
  bool empty() const { return mean.empty(); }
};

}  // namespace strider
