// Line-oriented text parsing shared by the ASF, AMC, BVH and CSV readers:
// LF or CRLF line endings, 1-based line numbers for error messages, and
// strict number parsing that rejects NaN, infinity and trailing garbage.
#pragma once
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace strider {

class LineReader {
 public:
  LineReader(std::string text, std::string file);
  // Next line without its line ending; false at end of input.
  bool next(std::string_view& line);
  int line_number() const { return line_; }
  const std::string& file() const { return file_; }
  Where where(const std::string& field = "") const { return {file_, line_, field}; }

 private:
  std::string text_, file_;
  size_t pos_ = 0;
  int line_ = 0;
};

// Splits on spaces, tabs and (optionally) commas; empty tokens are dropped.
std::vector<std::string_view> split_tokens(std::string_view line, bool commas = false);
std::string_view trim(std::string_view s);
std::string to_lower(std::string_view s);
// One number through a printf format ("%.3f"), for tables and reports.
std::string format_number(double v, const char* printf_format = "%.3f");
// nlohmann::json's what() without its "[json.exception.parse_error.101] "
// prefix: users read what went wrong, not the library's error number.
std::string json_message(const std::exception& e);

// Parse a finite number or fail at `where` naming what was expected.
double parse_double(std::string_view token, const Where& where);
long long parse_int(std::string_view token, const Where& where);
// "WIDTHxHEIGHT" (x or X), each between 16 and 8192, nothing else; fails at
// `where` naming what was expected and what was found.
void parse_image_size(std::string_view text, const Where& where, int& width, int& height);

// Text safe inside HTML element content and attribute values (& < > " escaped).
std::string html_escape(const std::string& text);
// A message safe to print on one terminal line: control bytes and bytes
// outside printable ASCII/UTF-8 escaped (\n, \t, \x1b, ...), cut to at most
// `max_chars` characters with "..." (a file's bytes quoted in an error must
// not move the cursor, colour the terminal or fill the screen).
std::string printable(const std::string& text, size_t max_chars = 300);
// A CSV field (RFC 4180): quoted, with quotes doubled, when it holds a comma,
// a quote or a line break; as it is otherwise.
std::string csv_field(const std::string& text);

}  // namespace strider
