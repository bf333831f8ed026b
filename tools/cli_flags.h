// The one table of which CLI flag sets which library option: library code
// names options by field (core/option_label.h); at start-up the CLI labels
// each with its flag, so errors and hints read "--spp", not "view.spp".
#pragma once
#include <CLI/CLI.hpp>

#include "motion/load.h"

namespace strider {

void label_options_with_cli_flags();

// Finite numbers > 0 and >= 0, with short messages (CLI11's own let NaN
// through and print a 300-digit bound).
extern const CLI::Validator kPositive, kNonNegative;

// An output file name ending in one of `extensions` (".bvh", ".npy"), any
// case: a wrong one is a usage error before anything is read or written.
CLI::Validator output_extension(const std::vector<std::string>& extensions);

// How to read a clip: --skeleton, --joint-map, --source-fps, --units,
// --keep-first-frame (every command that reads motion files).
void add_clip_reading_options(CLI::App* cmd, LoadOptions& load);

}  // namespace strider
