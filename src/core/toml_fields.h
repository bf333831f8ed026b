// Reading TOML fields with errors that name the file, the line and the key
// (pbrt-style), shared by every TOML reader: control scripts, shot files,
// batch manifests. `part` prefixes the key in messages ("shot" → "shot.fps";
// empty for top-level keys).
#pragma once
#include <toml++/toml.h>

#include <filesystem>
#include <string>
#include <vector>

namespace strider {

// Parses TOML text; a syntax error fails as "NAME:LINE: description".
toml::table parse_toml(const std::string& text, const std::string& name);

struct TomlFields {
  std::string file;             // named in errors
  std::filesystem::path base;   // relative paths resolve against it

  int line(const toml::node& n) const { return int(n.source().begin.line); }
  [[noreturn]] void error(const toml::node& n, const std::string& key, const std::string& message) const;
  std::string key(const std::string& part, const std::string& name) const { return part.empty() ? name : part + "." + name; }

  // Fails on the first key of `t` not in `allowed`, listing them.
  void check_keys(const toml::table& t, const std::string& part, const std::vector<std::string>& allowed) const;
  // Optional fields: `fallback` when absent. Integers are accepted where numbers are expected.
  double number(const toml::table& t, const std::string& part, const char* name, double fallback, double lo = -1e9,
                double hi = 1e9) const;
  int integer(const toml::table& t, const std::string& part, const char* name, int fallback, int lo, int hi) const;
  bool boolean(const toml::table& t, const std::string& part, const char* name, bool fallback) const;
  std::string text(const toml::table& t, const std::string& part, const char* name, const std::string& fallback) const;
  // `name` relative to `base` unless absolute.
  std::filesystem::path resolve(const std::string& name) const;
};

}  // namespace strider
