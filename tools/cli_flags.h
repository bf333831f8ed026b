// The one table of which CLI flag sets which library option: library code
// names options by field (core/option_label.h); at start-up the CLI labels
// each with its flag, so errors and hints read "--spp", not "view.spp".
#pragma once

namespace strider {

void label_options_with_cli_flags();

}  // namespace strider
