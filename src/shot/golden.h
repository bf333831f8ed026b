// Golden-image tests of shots: render fixed shots and compare their images
// with stored goldens, idiff-style (compose/compare.h): a pixel fails when a
// channel differs by more than `pixel_threshold` (0-255), a file fails when
// more than `max_failing_share` of its pixels fail or its mean channel
// difference passes `max_mean_difference` (0-255). Compared per shot: the
// strip, the sequence still, and the first, middle and last frame (the PNG,
// and the EXR when the shot writes AOVs, as a mosaic of beauty, depth,
// normal, albedo and id pictures). Goldens live in GOLDENS/SHOT_NAME/ and
// change only by an explicit update. On a failure the report folder gets
// expected, actual and diff images and an index.html showing them.
// `strider golden` runs it for users' own shots and models; tests/golden
// runs it for ours (docs/shots.md, "Golden-image tests").
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "compose/picture.h"
#include "shot/shot_render.h"

namespace strider {

struct GoldenOptions {
  std::filesystem::path goldens;  // GOLDENS/SHOT_NAME/FILE
  std::filesystem::path report;   // where renders, diffs and index.html go
  bool update = false;            // write the goldens from this render instead of comparing
  int pixel_threshold = 24;
  double max_failing_share = 0.002;
  double max_mean_difference = 1.0;
  ShotOverrides overrides;
  ShotPaths paths = default_shot_paths();
};

struct GoldenFile {
  std::string shot, file;  // file relative to the shot's folder
  bool missing = false;    // no golden yet
  bool passed = false;
  int max_difference = 0;
  double failing_share = 0;
  double mean_difference = 0;  // mean absolute channel difference, 0-255
};

struct GoldenReport {
  std::vector<GoldenFile> files;
  int failed = 0, updated = 0;
  std::filesystem::path index;  // report/index.html
};

GoldenReport run_golden(const std::vector<std::filesystem::path>& shots, const GoldenOptions& options);

// The files of a rendered shot folder that goldens cover (relative paths).
std::vector<std::string> golden_files(const std::filesystem::path& shot_dir);

// An EXR's channels as one comparable picture: beauty | depth | normal | albedo | id, side by side.
Picture aov_mosaic(const std::filesystem::path& exr);

}  // namespace strider
