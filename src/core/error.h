// Errors with context: every user-facing failure names where it happened
// (file, line, field) and what was expected, pbrt-style.
#pragma once
#include <stdexcept>
#include <string>

namespace strider {

// An error in the user's input or environment. The CLI prints what() and
// exits with status 2; it is never a crash.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// Where an error happened: a file, optionally a line (1-based) and a field.
struct Where {
  std::string file;
  int line = 0;
  std::string field;
};

// "file:line: field: message" with the empty parts left out.
std::string format_where(const Where& where, const std::string& message);

[[noreturn]] void fail(const Where& where, const std::string& message);
[[noreturn]] void fail(const std::string& message);

}  // namespace strider
