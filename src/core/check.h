// Invariant checks for programmer errors, kept apart from the user's errors
// (core/error.h). A failed check is a bug in strider, not in the input: it
// throws InternalError naming the source line and the condition, and the CLI
// reports it as an internal error (exit status 3), never a crash. Library
// code states its invariants in its own terms; it never names a CLI flag.
//   STRIDER_CHECK(x.cols() == 7, "mapper input must have 7 channels");
#pragma once
#include <stdexcept>
#include <string>

namespace strider {

class InternalError : public std::logic_error {
 public:
  explicit InternalError(const std::string& message) : std::logic_error(message) {}
};

// "src/synth/x.cpp:12: check failed: cond: message"; the path from src/ on.
[[noreturn]] void check_failed(const char* file, int line, const char* condition, const std::string& message);

}  // namespace strider

#define STRIDER_CHECK(condition, message)                                                 \
  do {                                                                                    \
    if (!(condition)) ::strider::check_failed(__FILE__, __LINE__, #condition, (message)); \
  } while (0)
