// The `control` subcommand: read a control script, summarize, plot, export.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace strider::cli {

std::function<bool()> add_control_command(CLI::App& app);

}  // namespace strider::cli
