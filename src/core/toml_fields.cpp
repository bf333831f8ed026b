#include "core/toml_fields.h"

#include <cmath>
#include <cstdio>
#include <set>

#include "core/error.h"

namespace strider {

toml::table parse_toml(const std::string& text, const std::string& name) {
  try {
    return toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    fail(Where{name, int(e.source().begin.line)}, std::string(e.description()));
  }
}

void TomlFields::error(const toml::node& n, const std::string& k, const std::string& message) const {
  fail(Where{file, line(n), k}, message);
}

void TomlFields::check_keys(const toml::table& t, const std::string& part, const std::vector<std::string>& allowed) const {
  std::set<std::string> ok(allowed.begin(), allowed.end());
  for (auto& [k, v] : t) {
    if (ok.count(std::string(k.str()))) continue;
    std::string list;
    for (auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    error(v, key(part, std::string(k.str())), "unknown key; expected one of: " + list);
  }
}

double TomlFields::number(const toml::table& t, const std::string& part, const char* name, double fallback, double lo,
                          double hi) const {
  const toml::node* n = t.get(name);
  if (!n) return fallback;
  double v = 0;
  if (auto f = n->value_exact<double>()) v = *f;
  else if (auto i = n->value_exact<int64_t>()) v = double(*i);
  else error(*n, key(part, name), "expected a number");
  if (!std::isfinite(v) || v < lo || v > hi) {
    char msg[160];
    std::snprintf(msg, sizeof msg, "expected a value in [%g, %g], found %g", lo, hi, v);
    error(*n, key(part, name), msg);
  }
  return v;
}

int TomlFields::integer(const toml::table& t, const std::string& part, const char* name, int fallback, int lo, int hi) const {
  const toml::node* n = t.get(name);
  if (!n) return fallback;
  auto i = n->value_exact<int64_t>();
  if (!i) error(*n, key(part, name), "expected a whole number");
  if (*i < lo || *i > hi)
    error(*n, key(part, name), "expected a value in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], found " +
                                   std::to_string(*i));
  return int(*i);
}

bool TomlFields::boolean(const toml::table& t, const std::string& part, const char* name, bool fallback) const {
  const toml::node* n = t.get(name);
  if (!n) return fallback;
  auto b = n->value_exact<bool>();
  if (!b) error(*n, key(part, name), "expected true or false");
  return *b;
}

std::string TomlFields::text(const toml::table& t, const std::string& part, const char* name, const std::string& fallback) const {
  const toml::node* n = t.get(name);
  if (!n) return fallback;
  auto s = n->value_exact<std::string>();
  if (!s) error(*n, key(part, name), "expected a string");
  return *s;
}

std::filesystem::path TomlFields::resolve(const std::string& name) const {
  std::filesystem::path p = name;
  return p.is_relative() ? base / p : p;
}

}  // namespace strider
