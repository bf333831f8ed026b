// What strider's three weights formats share (autoencoders strider-model-1,
// ControlMapper strider-controlmapper-1, FootstepNet strider-footstepnet-1):
// a safetensors file whose `__metadata__` names its format and holds its
// `config` and `info` as JSON, and one float32 tensor per parameter under
// the parameter's name. Every read names the file and the field it fails on.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/safetensors.h"
#include "nn/tensor.h"

namespace strider {

// A new file of `format` with `config`, `info` (left out when null) and the parameters' values.
SafeTensors weights_tensors(const std::string& format, const std::vector<nn::Param<float>*>& params, const nlohmann::json& config,
                            const nlohmann::json& info);

// Reads `path` and checks its format; `what` says what was expected ("a ControlMapper weights file").
SafeTensors read_weights_file(const std::filesystem::path& path, const std::string& format, const std::string& what);

// `__metadata__.KEY` as JSON (an object when `optional` and absent).
nlohmann::json metadata_json(const SafeTensors& st, const std::string& key, const std::string& ctx, bool optional = false);

// The parameters' values from their tensors, each checked for shape and finiteness.
void read_params(const SafeTensors& st, const std::vector<nn::Param<float>*>& params, const std::string& ctx);

// config[key], an integer in [min, max] (`fallback` when absent); fails at "config.KEY".
int config_int(const nlohmann::json& config, const std::string& key, int fallback, int min, int max, const std::string& ctx);

}  // namespace strider
