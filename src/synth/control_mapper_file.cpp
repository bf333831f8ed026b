#include "synth/control_mapper_file.h"

#include "core/error.h"
#include "core/safetensors.h"

namespace strider {

namespace {
constexpr const char* kFormat = "strider-controlmapper-1";

nlohmann::json parse_json(const SafeTensors& st, const std::string& key, const std::string& ctx) {
  try {
    return nlohmann::json::parse(st.meta(key, ctx));
  } catch (const nlohmann::json::exception& e) {
    fail(Where{ctx, 0, "__metadata__." + key}, std::string("invalid JSON: ") + e.what());
  }
}

int positive(const nlohmann::json& c, const char* key, const std::string& ctx) {
  if (!c.contains(key) || !c[key].is_number_integer() || c[key].get<int>() < 0)
    fail(Where{ctx, 0, std::string("config.") + key}, "expected a non-negative integer");
  return c[key].get<int>();
}
}  // namespace

void save_control_mapper(const std::filesystem::path& path, ControlMapper& mapper,
                         const std::filesystem::path& autoencoder, const nlohmann::json& info) {
  SafeTensors st;
  for (auto* p : mapper.params()) st.tensors[p->name] = st_float32(p->value.data(), p->shape());
  st.metadata["format"] = kFormat;
  st.metadata["config"] = mapper.config_json().dump();
  st.metadata["info"] = info.dump();
  std::filesystem::path base = std::filesystem::absolute(path).parent_path();
  st.metadata["autoencoder"] = std::filesystem::absolute(autoencoder).lexically_relative(base).generic_string();
  write_safetensors(path, st);
}

MapperFile load_control_mapper(const std::filesystem::path& path) {
  const std::string ctx = path.string();
  SafeTensors st = read_safetensors(path);
  if (st.metadata["format"] != kFormat)
    fail(Where{ctx, 0, "__metadata__.format"}, std::string("expected ") + kFormat + " (a ControlMapper weights file)");
  nlohmann::json c = parse_json(st, "config", ctx);
  ControlMapperConfig mc;
  mc.latent = positive(c, "latent", ctx);
  mc.stride = positive(c, "stride", ctx);
  mc.context = positive(c, "context", ctx);
  if (mc.latent == 0 || mc.stride == 0) fail(Where{ctx, 0, "config.latent"}, "latent and stride must be positive");
  if (!c.contains("hidden") || !c["hidden"].is_array()) fail(Where{ctx, 0, "config.hidden"}, "expected a list of layer widths");
  mc.hidden.clear();
  for (auto& h : c["hidden"]) {
    if (!h.is_number_integer() || h.get<int>() <= 0) fail(Where{ctx, 0, "config.hidden"}, "expected positive widths");
    mc.hidden.push_back(h.get<int>());
  }
  mc.relu_output = c.value("relu_output", false);
  mc.latent_sigma = c.value("latent_sigma", 0.0);
  if (!(mc.latent_sigma >= 0 && mc.latent_sigma < 100)) fail(Where{ctx, 0, "config.latent_sigma"}, "expected frames in [0, 100)");
  MapperFile f{ControlMapper(mc), {}, parse_json(st, "info", ctx)};
  for (auto* p : f.mapper.params()) {
    std::vector<float> v = st.floats(p->name, ctx, p->shape());
    std::copy(v.begin(), v.end(), p->value.data());
  }
  // Stored relative to the mapper; a mapper copied away from where it was
  // trained finds its autoencoder by file name in its own folder.
  std::filesystem::path folder = std::filesystem::absolute(path).parent_path();
  std::filesystem::path stored = st.meta("autoencoder", ctx);
  f.autoencoder = (folder / stored).lexically_normal();
  std::error_code ec;
  if (!std::filesystem::exists(f.autoencoder, ec) && std::filesystem::exists(folder / stored.filename(), ec))
    f.autoencoder = folder / stored.filename();
  return f;
}

}  // namespace strider
