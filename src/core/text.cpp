#include "core/text.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace strider {

LineReader::LineReader(std::string text, std::string file) : text_(std::move(text)), file_(std::move(file)) {}

bool LineReader::next(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  size_t end = text_.find('\n', pos_);
  if (end == std::string::npos) end = text_.size();
  line = std::string_view(text_).substr(pos_, end - pos_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  pos_ = end + 1;
  ++line_;
  return true;
}

std::vector<std::string_view> split_tokens(std::string_view line, bool commas) {
  std::vector<std::string_view> out;
  size_t i = 0;
  auto is_sep = [&](char c) { return c == ' ' || c == '\t' || c == '\r' || (commas && c == ','); };
  while (i < line.size()) {
    while (i < line.size() && is_sep(line[i])) ++i;
    size_t start = i;
    while (i < line.size() && !is_sep(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace((unsigned char)s.front())) s.remove_prefix(1);
  while (!s.empty() && std::isspace((unsigned char)s.back())) s.remove_suffix(1);
  return s;
}

std::string to_lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = char(std::tolower((unsigned char)c));
  return out;
}

double parse_double(std::string_view token, const Where& where) {
  double value = 0;
  const char* begin = token.data();
  const char* end = begin + token.size();
  if (begin != end && *begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end) fail(where, "expected a number, found '" + std::string(token) + "'");
  if (!std::isfinite(value)) fail(where, "expected a finite number, found '" + std::string(token) + "'");
  return value;
}

long long parse_int(std::string_view token, const Where& where) {
  long long value = 0;
  auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || ptr != token.data() + token.size()) fail(where, "expected an integer, found '" + std::string(token) + "'");
  return value;
}

void parse_image_size(std::string_view text, const Where& where, int& width, int& height) {
  const size_t x = text.find_first_of("xX");
  int w = 0, h = 0;
  auto whole_int = [](std::string_view t, int& v) {
    auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return !t.empty() && ec == std::errc() && ptr == t.data() + t.size();
  };
  if (x == std::string_view::npos || !whole_int(text.substr(0, x), w) || !whole_int(text.substr(x + 1), h) || w < 16 || h < 16 ||
      w > 8192 || h > 8192)
    fail(where, "expected WIDTHxHEIGHT between 16x16 and 8192x8192, found '" + std::string(text) + "'");
  width = w;
  height = h;
}

std::string format_number(double v, const char* printf_format) {
  char buf[64];
  std::snprintf(buf, sizeof buf, printf_format, v);
  return buf;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

std::string printable(const std::string& text, size_t max_chars) {
  std::string out;
  auto escape = [&](unsigned char c) {
    char buf[8];
    if (c == '\n')
      std::snprintf(buf, sizeof buf, "\\n");
    else if (c == '\t')
      std::snprintf(buf, sizeof buf, "\\t");
    else if (c == '\r')
      std::snprintf(buf, sizeof buf, "\\r");
    else
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
    out += buf;
  };
  size_t i = 0;
  while (i < text.size() && out.size() < max_chars) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += char(c), ++i;
      continue;
    }
    // A well-formed UTF-8 sequence of a printable character (not C1 controls) stays as it is.
    int n = c >= 0xc2 && c <= 0xdf ? 2 : c >= 0xe0 && c <= 0xef ? 3 : c >= 0xf0 && c <= 0xf4 ? 4 : 0;
    bool ok = n > 0 && i + size_t(n) <= text.size();
    for (int k = 1; ok && k < n; ++k) ok = (static_cast<unsigned char>(text[i + size_t(k)]) & 0xc0) == 0x80;
    if (ok && c == 0xc2 && static_cast<unsigned char>(text[i + 1]) < 0xa0) ok = false;  // U+0080..U+009F
    if (ok) {
      out.append(text, i, size_t(n));
      i += size_t(n);
    } else {
      escape(c);
      ++i;
    }
  }
  if (i < text.size()) out += "...";
  return out;
}

std::string json_message(const std::exception& e) {
  std::string m = e.what();
  if (m.rfind("[json.exception.", 0) == 0 && m.find("] ") != std::string::npos) m = m.substr(m.find("] ") + 2);
  return m;
}

}  // namespace strider
