// A dataset description: several folders of clips, each with its own rig,
// frame rate and split, read as one training or evaluation set
// (docs/models.md "Training on several sources").
//
//   # datasets/cmu_bandai.toml
//   [[source]]
//   name = "cmu"                       # prefixes its groups: "cmu:16"
//   folder = "../shared/mocap/cmu"     # relative to this file
//   group_field = 0                    # which '_' field of a file name is the split's unit (16_15 → 16)
//   validation = ["13", "49"]
//   test = ["09", "35"]
//   skeleton_for = { "35" = "09.asf" } # AMC subjects without an ASF of their own
//
//   [[source]]
//   name = "bandai"
//   folder = "../shared/mocap/bandai"
//   group_field = 2                    # dataset-1_walk-left_sad_001 → sad (the style)
//   content_field = 1                  # → walk-left (what eval groups by)
//   validation = [...]
//   test = [...]
//
// Each clip's subject becomes "SOURCE:GROUP", and the split is the sources'
// validation and test groups so qualified; everything else trains. Every
// reader of clips takes a description where it takes a folder
// (synth/dataset.h load_clips), so train, eval, motion matching and the
// control range all read it the same way.
#pragma once
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace strider {

struct Split;

struct DataSource {
  std::string name;
  std::filesystem::path folder;  // resolved against the description's folder
  int group_field = 0, content_field = -1;  // -1: no content in the names
  std::set<std::string> validation, test;   // unqualified groups
  std::map<std::string, std::string> skeleton_for;
  int line = 0;  // of its [[source]] table
};

struct DatasetDescription {
  std::filesystem::path file;
  std::vector<DataSource> sources;
};

// A .toml path is a description; anything else is a folder of clips.
bool is_dataset_description(const std::filesystem::path& path);
// Reads and checks a description: unknown keys, missing folders, a group in
// both validation and test, two sources with one name fail naming the file,
// the line and the key.
DatasetDescription read_dataset_description(const std::filesystem::path& file);
// The split the description names, groups qualified by their source.
Split split_of(const DatasetDescription& description);

// Field `index` of a file stem split at '_' ("" when it has fewer fields).
std::string name_field(const std::filesystem::path& path, int index);

// The folder clip paths are written relative to in model cards: the folder
// itself, or a description's folder.
std::filesystem::path dataset_root(const std::filesystem::path& data);

}  // namespace strider
