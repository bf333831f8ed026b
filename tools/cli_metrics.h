// The `metrics` subcommand: score any motion files, alone or against a
// ground truth, with eval's metrics (synth/clip_metrics.h); Markdown, CSV
// and JSON (docs/bring-your-own.md).
#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace strider::cli {

std::function<bool()> add_metrics_command(CLI::App& app);

}  // namespace strider::cli
