// How the front end names a library option in messages. Library code names
// its options by field ("view.spp", "load.keep_first_frame") and never a CLI
// flag; the CLI registers its flags at start-up (tools/cli_flags.cpp), so
// errors (core/error.h fills Where::field through this) and hints read in the
// user's terms. An option nobody registered is named by its field.
#pragma once
#include <string>

namespace strider {

void set_option_label(const std::string& field, const std::string& label);
std::string option_label(const std::string& field);

}  // namespace strider
