#include "synth/weights_file.h"

#include "core/error.h"
#include "core/text.h"

namespace strider {

SafeTensors weights_tensors(const std::string& format, const std::vector<nn::Param<float>*>& params, const nlohmann::json& config,
                            const nlohmann::json& info) {
  SafeTensors st;
  for (auto* p : params) st.tensors[p->name] = st_float32(p->value.data(), p->shape());
  st.metadata["format"] = format;
  st.metadata["config"] = config.dump();
  if (!info.is_null()) st.metadata["info"] = info.dump();
  return st;
}

SafeTensors read_weights_file(const std::filesystem::path& path, const std::string& format, const std::string& what) {
  SafeTensors st = read_safetensors(path);
  auto it = st.metadata.find("format");
  if (it == st.metadata.end() || it->second != format)
    fail(Where{path.string(), 0, "__metadata__.format"}, "expected \"" + format + "\" (" + what + ")");
  return st;
}

nlohmann::json metadata_json(const SafeTensors& st, const std::string& key, const std::string& ctx, bool optional) {
  if (optional && !st.metadata.count(key)) return nlohmann::json::object();
  try {
    return nlohmann::json::parse(st.meta(key, ctx));
  } catch (const nlohmann::json::exception& e) {
    fail(Where{ctx, 0, "__metadata__." + key}, "invalid JSON: " + json_message(e));
  }
}

void read_params(const SafeTensors& st, const std::vector<nn::Param<float>*>& params, const std::string& ctx) {
  for (auto* p : params) {
    std::vector<float> v = st.floats(p->name, ctx, p->shape());
    std::copy(v.begin(), v.end(), p->value.data());
  }
}

int config_int(const nlohmann::json& c, const std::string& key, int fallback, int min, int max, const std::string& ctx) {
  if (!c.is_object() || !c.contains(key)) return fallback;
  const nlohmann::json& v = c[key];
  if (!v.is_number_integer() || v.get<int64_t>() < min || v.get<int64_t>() > max)
    fail(Where{ctx, 0, "config." + key}, "expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  return v.get<int>();
}

}  // namespace strider
