#include "tools/cli_flags.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>

#include "core/option_label.h"

namespace strider {

void label_options_with_cli_flags() {
  static const std::pair<const char*, const char*> kFlags[] = {
      {"batch.allow_outside", "--allow-outside"},
      {"batch.fail_fast", "--fail-fast"},
      {"batch.shard", "--shard"},
      {"control.max_seconds", "--max-seconds"},
      {"eval.data", "--data"},
      {"eval.figure_window", "--figure-window"},
      {"golden.goldens", "--goldens"},
      {"load.array_fps", "--array-fps"},
      {"load.joint_map", "--joint-map"},
      {"load.keep_first_frame", "--keep-first-frame"},
      {"load.layout", "--layout"},
      {"load.metres_per_unit", "--units"},
      {"load.sample", "--sample"},
      {"load.up", "--up"},
      {"motion.skeleton", "--skeleton"},
      {"render.quality", "--quality"},
      {"report.figure_clip", "--figure-clip"},
      {"synthesizer.data", "--data"},
      {"synthesizer.kind", "--model"},
      {"train.data", "--data"},
      {"train.lr", "--lr"},
      {"train.resume", "--resume"},
      {"view.fps", "--fps"},
      {"view.frames", "--frames"},
      {"view.size", "--size"},
      {"view.spp", "--spp"},
  };
  for (const auto& [field, flag] : kFlags) set_option_label(field, flag);
}

namespace {
CLI::Validator finite_at_least(double least, bool strict, const char* name) {
  return CLI::Validator(
      [least, strict](std::string& text) {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        const bool ok = !text.empty() && !*end && std::isfinite(v) && (strict ? v > least : v >= least);
        return ok ? std::string() : std::string("expected a finite number ") + (strict ? "> 0" : ">= 0") + ", found '" + text + "'";
      },
      name);
}
}  // namespace

const CLI::Validator kPositive = finite_at_least(0, true, "NUMBER > 0");
const CLI::Validator kNonNegative = finite_at_least(0, false, "NUMBER >= 0");

CLI::Validator output_extension(const std::vector<std::string>& extensions) {
  std::string names;
  for (size_t i = 0; i < extensions.size(); ++i)
    names += (i == 0 ? "" : i + 1 == extensions.size() ? " or " : ", ") + extensions[i];
  return CLI::Validator(
      [extensions, names](std::string& value) -> std::string {
        std::string ext = std::filesystem::path(value).extension().string();
        for (char& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
        if (std::find(extensions.begin(), extensions.end(), ext) != extensions.end()) return "";
        return "expected a " + names + " file name, found '" + value + "'";
      },
      "FILE" + names);
}

void add_clip_reading_options(CLI::App* cmd, LoadOptions& load) {
  cmd->add_option("--skeleton", load.skeleton, "ASF skeleton for an AMC (default: SUBJECT.asf beside it)");
  cmd->add_option("--joint-map", load.joint_map, "TOML joint map for a rig strider does not know (docs/joint-maps.md)");
  cmd->add_option("--source-fps", load.source_fps, "frame rate of an AMC file (it stores none)")->default_val(120)->check(kPositive);
  cmd->add_option("--array-fps", load.array_fps, "frame rate of a .npy joint array, or of an SMPL parameter .npz that stores none (default: the layout's: cmu21 60, smpl22 20, smpl24 30, h36m17/h36m32 50)")
      ->check(kPositive);
  cmd->add_option("--units", load.metres_per_unit, "metres per BVH or joint-array unit (default: guessed from the leg length)")
      ->check(kPositive);
  cmd->add_option("--layout", load.layout, "joint layout of a .npy array: cmu21, smpl22 (HumanML3D), smpl24, h36m17, h36m32, or a TOML layout file (default: by joint count)");
  cmd->add_option("--up", load.up, "up axis of a .npy array: y or z (default: where the head is above the feet)")
      ->check(CLI::IsMember({"y", "z"}));
  cmd->add_option("--sample", load.sample, "which motion of a batch array (N, J, 3, T)")->default_val(0)->check(kNonNegative);
  cmd->add_flag("--keep-first-frame", load.keep_first_frame,
                "keep a first frame that looks like a bind pose (T-pose, or a jump into frame 1); dropped by default");
}

}  // namespace strider
