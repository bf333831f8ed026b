// The `render`, `batch` and `golden` subcommands: shot files → frames,
// strip, sequence still, video and shot.json; many of them; and golden-image
// tests of them (docs/shots.md).
#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace strider::cli {

std::function<bool()> add_render_commands(CLI::App& app);

}  // namespace strider::cli
