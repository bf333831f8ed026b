// What every fuzz target shares (docs/reliability.md, "Fuzzing").
//
// strider's readers take paths, as users hand them files, so a target writes
// libFuzzer's input to a file in a per-process scratch folder and reads it
// back through the real reader. The one accepted outcome of bad input is an
// InputError (a located message, exit status 2 in the CLI); anything else --
// an InternalError, another exception, a sanitizer report, a hang past
// -timeout or an allocation past -malloc_limit_mb -- is a finding.
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/error.h"

namespace strider::fuzz {

// The process's scratch folder (under $TMPDIR, removed at exit). Each
// target is the working folder's only user, so fixed names are safe.
const std::filesystem::path& scratch_dir();

// Writes the input to scratch_dir() / name and returns that path.
std::filesystem::path write_input(const uint8_t* data, size_t size, const std::string& name);
std::filesystem::path write_text(const std::string& text, const std::string& name);

// Runs `read`; returns quietly when it refuses the input with an InputError.
template <class Read>
void expect_only_input_errors(Read&& read) {
  try {
    read();
  } catch (const InputError&) {
  }
}

}  // namespace strider::fuzz
