#include "synth/model_registry.h"

#include <cmath>
#include <cstdlib>

#include "synth/conv_ae.h"
#include "synth/ff_encoder_ae.h"
#include "synth/transformer_ae.h"

namespace strider {

const std::vector<ModelKind>& model_kinds() {
  // The registry: one line per kind, each kind's descriptor beside its model.
  static const std::vector<ModelKind> kinds = {transformer_ae_kind(), conv_ae_kind(), feed_forward_encoder_ae_kind()};
  return kinds;
}

const ModelKind* find_model_kind(const std::string& name) {
  for (const ModelKind& k : model_kinds())
    if (k.name == name) return &k;
  return nullptr;
}

std::vector<std::string> model_kind_names() {
  std::vector<std::string> names;
  for (const ModelKind& k : model_kinds()) names.push_back(k.name);
  return names;
}

namespace {

std::string quoted_list(const std::vector<std::string>& items) {
  std::string s;
  for (size_t i = 0; i < items.size(); ++i) s += (i ? (i + 1 == items.size() ? " or \"" : ", \"") : "\"") + items[i] + "\"";
  return s;
}

std::string range_text(const ConfigField& f) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "a number in [%g, %g)", f.min, f.max);
  return buf;
}

// The field's value as given, checked; `v` is a JSON value from a file or the CLI.
nlohmann::json checked_value(const ConfigField& f, const nlohmann::json& v, const Where& where) {
  switch (f.type) {
    case ConfigField::Type::Count: {
      // A bound per field keeps a 1 KB file from asking for gigabytes of weights.
      const int64_t most = f.max > 0 ? int64_t(f.max) : 1000000;
      if (!v.is_number_integer() || v.get<int64_t>() < 1) fail(where, "expected a positive integer");
      if (v.get<int64_t>() > most) fail(where, "expected a positive integer of at most " + std::to_string(most));
      return v.get<int>();
    }
    case ConfigField::Type::Number: {
      if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < f.min || v.get<double>() >= f.max)
        fail(where, "expected " + range_text(f));
      return v.get<double>();
    }
    case ConfigField::Type::Choice:
      if (!v.is_string() || std::find(f.choices.begin(), f.choices.end(), v.get<std::string>()) == f.choices.end())
        fail(where, "expected " + quoted_list(f.choices) + (v.is_string() ? ", found \"" + v.get<std::string>() + "\"" : ""));
      return v;
    case ConfigField::Type::Flag:
      if (!v.is_boolean()) fail(where, "expected true or false");
      return v;
  }
  return v;
}

}  // namespace

nlohmann::json complete_config(const ModelKind& kind, const nlohmann::json& given, const FieldWhere& where) {
  if (!given.is_object()) fail(where(""), "expected a JSON object");
  for (const auto& [key, value] : given.items()) {
    if (key == "kind") continue;
    bool known = false;
    for (const ConfigField& f : kind.fields) known = known || f.key == key;
    if (!known) fail(where(key), "not a field of " + kind.name + " (" + kind.label + ")");
  }
  nlohmann::json config = {{"kind", kind.name}};
  for (const ConfigField& f : kind.fields)
    config[f.key] = checked_value(f, given.contains(f.key) ? given[f.key] : f.fallback, where(f.key));
  if (kind.check) kind.check(config, where);
  return config;
}

nlohmann::json field_value_from_text(const ConfigField& f, const std::string& text, const Where& where) {
  switch (f.type) {
    case ConfigField::Type::Count: {
      char* end = nullptr;
      long long v = std::strtoll(text.c_str(), &end, 10);
      if (text.empty() || *end) fail(where, "expected a positive integer, found '" + text + "'");
      return v;
    }
    case ConfigField::Type::Number: {
      char* end = nullptr;
      double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end) fail(where, "expected " + range_text(f) + ", found '" + text + "'");
      return v;
    }
    case ConfigField::Type::Choice:
      return text;
    case ConfigField::Type::Flag:
      return text == "true";
  }
  return text;
}

std::unique_ptr<Autoencoder> make_autoencoder(const nlohmann::json& config, const std::string& ctx) {
  const std::string name = config.is_object() ? config.value("kind", "") : "";
  const ModelKind* kind = find_model_kind(name);
  if (!kind) fail(Where{ctx, 0, "config.kind"}, "expected " + quoted_list(model_kind_names()) + ", found \"" + name + "\"");
  FieldWhere where = [&](const std::string& key) { return Where{ctx, 0, key.empty() ? "config" : "config." + key}; };
  return kind->make(complete_config(*kind, config, where));
}

}  // namespace strider
