#include "tools/cli_metrics.h"

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/files.h"
#include "core/log.h"
#include "core/text.h"
#include "shot/any_motion.h"
#include "shot/metrics_table.h"
#include "tools/cli_flags.h"

namespace strider::cli {

std::function<bool()> add_metrics_command(CLI::App& app) {
  struct Args {
    std::vector<std::string> motions;
    std::string truth, align = "root", out = "renders/metrics";
    LoadOptions load;
  };
  auto a = std::make_shared<Args>();
  auto* c = app.add_subcommand("metrics",
                               "score motion files with eval's metrics (MPJPE, MSD, MAC, skating, jerk, ground contact, control "
                               "following), alone or against --truth: Markdown, CSV, JSON");
  c->add_option("MOTION", a->motions, "motion files (.amc, .bvh, strider's .npz, AMASS .npz, joint arrays .npy)")->required();
  c->add_option("--truth", a->truth, "ground-truth clip; without it only the truth-free metrics are reported");
  c->add_option("--align", a->align,
                "world MPJPE after: none (as placed), root (first root frame onto the truth's), procrustes (best yaw and "
                "ground shift over all frames)")
      ->default_val(a->align)
      ->check(CLI::IsMember({"none", "root", "procrustes"}));
  c->add_option("-o,--out", a->out, "output folder for metrics.md, metrics.csv and metrics.json")->default_val(a->out);
  add_clip_reading_options(c, a->load);
  return [a, c]() {
    if (!*c) return false;
    Alignment align = Alignment::root;
    parse_alignment(a->align, align);
    Features truth;
    const bool with_truth = !a->truth.empty();
    std::vector<MetricsRow> rows;
    if (with_truth) {
      truth = compute_features(load_any_motion(a->truth, a->load));
      rows.push_back({"truth: " + std::filesystem::path(a->truth).stem().string(), a->truth, clip_metrics(truth, nullptr)});
    }
    for (const std::string& path : a->motions) {
      Features f = compute_features(load_any_motion(path, a->load));
      if (with_truth && f.frames() != truth.frames())
        log_info(path + ": " + std::to_string(f.frames()) + " frames against the truth's " + std::to_string(truth.frames()) +
                 " (60 fps): scoring the first " + std::to_string(std::min(f.frames(), truth.frames())));
      rows.push_back({std::filesystem::path(path).stem().string(), path, clip_metrics(f, with_truth ? &truth : nullptr, align)});
    }
    std::printf("%s", metrics_markdown(rows, with_truth).c_str());
    std::fflush(stdout);
    const std::filesystem::path out = a->out;
    write_metrics_tables(out, rows, a->truth, a->align);
    log_info("wrote " + (out / "metrics.md").string() + ", metrics.csv and metrics.json");
    return true;
  };
}

}  // namespace strider::cli
