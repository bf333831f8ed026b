#include "tools/cli_flags.h"

#include <utility>

#include "core/option_label.h"

namespace strider {

void label_options_with_cli_flags() {
  static const std::pair<const char*, const char*> kFlags[] = {
      {"batch.fail_fast", "--fail-fast"},
      {"batch.shard", "--shard"},
      {"control.max_seconds", "--max-seconds"},
      {"eval.data", "--data"},
      {"eval.figure_window", "--figure-window"},
      {"golden.goldens", "--goldens"},
      {"load.joint_map", "--joint-map"},
      {"load.keep_first_frame", "--keep-first-frame"},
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

}  // namespace strider
