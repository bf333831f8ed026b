// The `train` and `eval` subcommands of the strider CLI (argument parsing
// only; the work is in synth/ and shot/).
#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace strider::cli {

// Registers the subcommands on `app`; returns the function that runs
// whichever of them was chosen (false when none was).
std::function<bool()> add_model_commands(CLI::App& app, int argc, char** argv);

}  // namespace strider::cli
