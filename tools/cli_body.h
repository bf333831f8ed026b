// The `body` subcommands: generate the default body, describe a body file.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace strider::cli {

std::function<bool()> add_body_commands(CLI::App& app);

}  // namespace strider::cli
