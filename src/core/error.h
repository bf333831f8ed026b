// Errors with context: every user-facing failure names where it happened
// (file, line, field) and what was expected, pbrt-style.
#pragma once
#include <stdexcept>
#include <string>

namespace strider {

// Where an error happened: a file, optionally a line (1-based) and a field.
// Library code names an option field in its own terms ("view.spp",
// "train.lr") and never a CLI flag; fail() shows the option as the front end
// labelled it (core/option_label.h), so CLI users read the flag.
struct Where {
  std::string file;
  int line = 0;
  std::string field;
};

// "file:line: field: message" with the empty parts left out.
std::string format_where(const Where& where, const std::string& message);

// An error in the user's input or environment. The CLI prints what() and
// exits with status 2; it is never a crash. Programmer errors are
// InternalError (core/check.h).
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message), message_(message) {}
  InputError(const Where& where, const std::string& message)
      : std::runtime_error(format_where(where, message)), where_(where), message_(message) {}
  const Where& where() const { return where_; }
  const std::string& message() const { return message_; }  // without the location

 private:
  Where where_;
  std::string message_;
};

[[noreturn]] void fail(const Where& where, const std::string& message);
[[noreturn]] void fail(const std::string& message);

}  // namespace strider
