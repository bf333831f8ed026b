// `strider batch MANIFEST.toml`: many shots for a paper or a regression run.
//   out = "renders/paper"          # output root (default renders/batch; --out wins)
//   [[shot]]  file = "scenes/demo.toml"
//   [[shot]]  glob = "figures/*.toml"   (a pattern in the last path component, sorted)
// The expanded list (manifest order, globs sorted, duplicates dropped) is
// split by --shard I/N deterministically: shot k (0-based) belongs to
// shard (k mod N) + 1, so a Slurm array or a Kubernetes indexed Job renders
// one slice per node into a shared output root. A shot whose shot.json
// records the same input hash is skipped (up to date). After its shots, each
// run rewrites the index of everything in the root: index.html (thumbnails,
// strips, stills, videos) and index.csv (timings).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "shot/shot_render.h"

namespace strider {

struct Shard {
  int index = 1, count = 1;  // 1-based index of count
};
// "I/N" (empty: 1/1); fails naming --shard on anything else.
Shard parse_shard(const std::string& text);

struct BatchOptions {
  ShotOverrides overrides;
  ShotPaths paths = default_shot_paths();
  std::filesystem::path out_root;  // empty: the manifest's `out`, else renders/batch
  Shard shard;
  int jobs = 1;
  bool force = false;
  bool fail_fast = false;      // a shot file that cannot be read stops the batch before anything renders
  bool allow_outside = false;  // the manifest's paths may leave its folder and the working folder
};

struct BatchReport {
  int rendered = 0, skipped = 0, in_other_shards = 0;
  std::filesystem::path out_root, index;
};

// The manifest's shot files in batch order (before sharding). Its `out`,
// `file` and `glob` paths must resolve inside the manifest's folder or the
// working folder (symbolic links followed), unless `allow_outside`: a
// manifest from elsewhere cannot make strider read or write across the
// machine. A glob matches hidden files only when its pattern starts with '.'.
std::vector<std::filesystem::path> manifest_shots(const std::filesystem::path& manifest, std::filesystem::path* out_root = nullptr,
                                                  bool allow_outside = false);
// The shots of one shard, from the full list.
std::vector<std::filesystem::path> shard_slice(const std::vector<std::filesystem::path>& shots, const Shard& shard);

// Reads every shot file first and reports all that cannot be read; unless
// fail_fast, renders the shard's other shots. Fails (after finishing the
// others) naming every shot of the shard that could not be read or rendered.
BatchReport run_batch(const std::filesystem::path& manifest, const BatchOptions& options);

// Rewrites OUT_ROOT/index.html and index.csv from every OUT_ROOT/*/shot.json.
std::filesystem::path write_batch_index(const std::filesystem::path& out_root);

}  // namespace strider
