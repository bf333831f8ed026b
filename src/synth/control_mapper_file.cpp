#include "synth/control_mapper_file.h"

#include "core/error.h"
#include "core/files.h"
#include "core/safetensors.h"
#include "synth/weights_file.h"

namespace strider {

void save_control_mapper(const std::filesystem::path& path, ControlMapper& mapper, const std::filesystem::path& autoencoder,
                         const nlohmann::json& info) {
  SafeTensors st = weights_tensors(kMapperFileFormat, mapper.params(), mapper.config_json(), info);
  std::filesystem::path base = std::filesystem::absolute(path).parent_path();
  st.metadata["autoencoder"] = std::filesystem::absolute(autoencoder).lexically_relative(base).generic_string();
  write_safetensors(path, st);
}

MapperFile load_control_mapper(const std::filesystem::path& path) {
  const std::string ctx = path.string();
  SafeTensors st = read_weights_file(path, kMapperFileFormat, "a ControlMapper weights file");
  nlohmann::json c = metadata_json(st, "config", ctx);
  if (!c.is_object()) fail(Where{ctx, 0, "__metadata__.config"}, "expected a JSON object");
  ControlMapperConfig mc;
  for (const char* key : {"latent", "stride", "context"})
    if (!c.contains(key)) fail(Where{ctx, 0, std::string("config.") + key}, "missing");
  mc.latent = config_int(c, "latent", 0, 1, 4096, ctx);
  mc.stride = config_int(c, "stride", 0, 1, 64, ctx);
  mc.context = config_int(c, "context", 0, 0, 10000, ctx);
  if (!c.contains("hidden") || !c["hidden"].is_array()) fail(Where{ctx, 0, "config.hidden"}, "expected a list of layer widths");
  mc.hidden.clear();
  for (auto& h : c["hidden"]) {
    if (!h.is_number_integer() || h.get<int64_t>() <= 0 || h.get<int64_t>() > 16384)
      fail(Where{ctx, 0, "config.hidden"}, "expected widths in [1, 16384]");
    mc.hidden.push_back(h.get<int>());
  }
  if (c.contains("relu_output") && !c["relu_output"].is_boolean()) fail(Where{ctx, 0, "config.relu_output"}, "expected true or false");
  if (c.contains("latent_sigma") && !c["latent_sigma"].is_number()) fail(Where{ctx, 0, "config.latent_sigma"}, "expected a number of frames");
  mc.relu_output = c.value("relu_output", false);
  mc.latent_sigma = c.value("latent_sigma", 0.0);
  if (!(mc.latent_sigma >= 0 && mc.latent_sigma < 100)) fail(Where{ctx, 0, "config.latent_sigma"}, "expected frames in [0, 100)");
  MapperFile f{ControlMapper(mc), {}, metadata_json(st, "info", ctx, true)};
  if (!f.info.is_object() && !f.info.is_null()) fail(Where{ctx, 0, "__metadata__.info"}, "expected a JSON object");
  read_params(st, f.mapper.params(), ctx);
  // Stored relative to the mapper; a mapper copied away from where it was
  // trained finds its autoencoder by file name in its own folder.
  std::filesystem::path folder = std::filesystem::absolute(path).parent_path();
  std::filesystem::path stored = st.meta("autoencoder", ctx);
  f.autoencoder = (folder / stored).lexically_normal();
  std::error_code ec;
  if (!std::filesystem::exists(f.autoencoder, ec) && std::filesystem::exists(folder / stored.filename(), ec))
    f.autoencoder = folder / stored.filename();
  // Containment (issue 13): a weights file names no file outside its own
  // folder or the working folder. A copy beside the mapper always works.
  if (!path_inside(f.autoencoder, folder) && !path_inside(f.autoencoder, std::filesystem::current_path()))
    fail(Where{ctx, 0, "__metadata__.autoencoder"},
         "'" + stored.generic_string() + "' resolves to " + f.autoencoder.string() +
             ", outside the mapper's folder and the working folder; put the autoencoder beside the mapper as " +
             stored.filename().string());
  return f;
}

}  // namespace strider
