#include "tools/cli_control.h"

#include <memory>

#include "compose/picture.h"
#include "control/script.h"
#include "core/files.h"
#include "core/log.h"
#include "motion/replay_control.h"
#include "shot/control_report.h"
#include "synth/control_range.h"
#include "tools/cli_flags.h"

namespace strider::cli {

std::function<bool()> add_control_command(CLI::App& app) {
  struct Args {
    std::string script, plot, csv, models = "models/tae.safetensors";
  };
  auto a = std::make_shared<Args>();
  auto* c = app.add_subcommand("control", "read a control script (docs/control.md): summary, plot of the signals, CSV");
  c->add_option("SCRIPT", a->script, "control script (.toml)")->required();
  c->add_option("--plot", a->plot, "write a PNG of forward/sideways speed, turn rate and the ground path");
  c->add_option("-o,--out", a->csv, "write the per-frame signal as CSV")->check(output_extension({".csv"}));
  c->add_option("--model", a->models,
                "warn where the script leaves the control range this model was trained on "
                "(\"\" to skip)")
      ->default_val(a->models);
  return [a, c]() {
    if (!*c) return false;
    ReplayLoader replay = [](const std::filesystem::path& clip, int) { return replay_control(clip); };
    ControlScriptInfo info;
    ControlSignal s = read_control_script(a->script, replay, &info);
    // The model's range first: a broken model file fails before anything is printed.
    std::vector<std::string> warnings;
    std::string why;
    std::error_code ec;
    if (!a->models.empty() && std::filesystem::exists(a->models, ec)) {
      DatasetOptions d;
      d.skeleton_for_subject["35"] = "09.asf";
      ControlRange range;
      if (trained_control_range(a->models, d, range, why, cache_directory())) warnings = range_warnings(s, range, a->script, a->models);
    }
    std::printf("%s: %d part%s; %s\n", a->script.c_str(), info.parts, info.parts == 1 ? "" : "s", control_summary(s).c_str());
    std::fflush(stdout);
    for (const std::string& w : warnings) log_warn(w);
    if (!why.empty()) log_info("trained control range unknown: " + why);
    if (!a->plot.empty()) {
      write_picture(a->plot, control_plot(s, std::filesystem::path(a->script).filename().string()));
      log_info("wrote " + a->plot);
    }
    if (!a->csv.empty()) {
      write_file_atomic(a->csv, control_csv(s));
      log_info("wrote " + a->csv);
    }
    return true;
  };
}

}  // namespace strider::cli
