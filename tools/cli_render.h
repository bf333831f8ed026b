// The `render` and `batch` subcommands: shot files → frames, strip,
// sequence still, video and shot.json (docs/shots.md).
#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace strider::cli {

std::function<bool()> add_render_commands(CLI::App& app);

}  // namespace strider::cli
