// ControlMapper weights: safetensors with the MLP layers (`mlp.I.weight`
// (out, in), `mlp.I.bias` (out)) and in the metadata `format`
// ("strider-controlmapper-1"), `config` (JSON), `info` (JSON: data, command,
// results) and `autoencoder`: the frozen autoencoder's weights file, relative
// to the mapper's folder (or, when that is gone, the same file name in the
// mapper's folder), whose normalization the mapper's inputs use.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "synth/control_mapper.h"

namespace strider {

// The `format` metadata of these files.
inline constexpr const char* kMapperFileFormat = "strider-controlmapper-1";

struct MapperFile {
  ControlMapper mapper{ControlMapperConfig{}};
  std::filesystem::path autoencoder;  // resolved against the mapper's folder
  nlohmann::json info;
};

// `autoencoder` is stored relative to `path`'s folder.
void save_control_mapper(const std::filesystem::path& path, ControlMapper& mapper,
                         const std::filesystem::path& autoencoder, const nlohmann::json& info);
MapperFile load_control_mapper(const std::filesystem::path& path);

}  // namespace strider
