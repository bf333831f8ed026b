// The `synth` subcommand: control script → motion (.npz or .bvh).
#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace strider::cli {

std::function<bool()> add_synth_command(CLI::App& app);

}  // namespace strider::cli
