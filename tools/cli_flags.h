// The one table of which CLI flag sets which library option: library code
// names options by field (core/option_label.h); at start-up the CLI labels
// each with its flag, so errors and hints read "--spp", not "view.spp".
#pragma once
#include <CLI/CLI.hpp>

namespace strider {

void label_options_with_cli_flags();

// Finite numbers > 0 and >= 0, with short messages (CLI11's own let NaN
// through and print a 300-digit bound).
extern const CLI::Validator kPositive, kNonNegative;

}  // namespace strider
