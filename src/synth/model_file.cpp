#include "synth/model_file.h"

#include "core/error.h"
#include "core/safetensors.h"
#include "motion/features.h"
#include "synth/model_registry.h"
#include "synth/weights_file.h"

namespace strider {

namespace {

SafeTensors pack(Autoencoder& model, const Normalization& norm, const nlohmann::json& info) {
  SafeTensors st = weights_tensors(kModelFileFormat, model.params(), model.config(), info);
  st.tensors["norm.mean"] = st_float32(norm.mean, {kFeatures});
  st.tensors["norm.std"] = st_float32(norm.std, {kFeatures});
  return st;
}

void unpack(const SafeTensors& st, Autoencoder& model, Normalization& norm, const std::string& ctx) {
  read_params(st, model.params(), ctx);
  norm.mean = st.floats("norm.mean", ctx, {kFeatures});
  norm.std = st.floats("norm.std", ctx, {kFeatures});
}

void put(SafeTensors& st, const std::string& name, const nn::Matrix<float>& m, const std::vector<int64_t>& shape) {
  st.tensors[name] = st_float32(m.data(), shape);
}

void take(const SafeTensors& st, const std::string& name, nn::Matrix<float>& m, const std::vector<int64_t>& shape, const std::string& ctx) {
  std::vector<float> v = st.floats(name, ctx, shape);
  std::copy(v.begin(), v.end(), m.data());
}

}  // namespace

bool is_autoencoder_file(const std::filesystem::path& path) {
  SafeTensors st = read_safetensors(path);
  auto it = st.metadata.find("format");
  return it != st.metadata.end() && it->second == kModelFileFormat && !st.metadata.count("state");
}

void save_model(const std::filesystem::path& path, Autoencoder& model, const Normalization& norm, const nlohmann::json& info) {
  write_safetensors(path, pack(model, norm, info));
}

ModelFile load_model(const std::filesystem::path& path) {
  const std::string ctx = path.string();
  SafeTensors st = read_weights_file(path, kModelFileFormat, "a strider autoencoder weights file");
  ModelFile mf;
  mf.model = make_autoencoder(metadata_json(st, "config", ctx), ctx);
  unpack(st, *mf.model, mf.norm, ctx);
  mf.info = metadata_json(st, "info", ctx, true);
  if (!mf.info.is_object()) fail(Where{ctx, 0, "__metadata__.info"}, "expected a JSON object");
  return mf;
}

void save_checkpoint(const std::filesystem::path& path, Autoencoder& model, const Normalization& norm, const nlohmann::json& state) {
  SafeTensors st = pack(model, norm, nullptr);
  for (auto* p : model.params()) {
    put(st, "adam.m." + p->name, p->m, p->shape());
    put(st, "adam.v." + p->name, p->v, p->shape());
  }
  st.metadata["state"] = state.dump();
  write_safetensors(path, st);
}

nlohmann::json load_checkpoint(const std::filesystem::path& path, Autoencoder& model, Normalization& norm) {
  const std::string ctx = path.string();
  SafeTensors st = read_safetensors(path);
  nlohmann::json config = metadata_json(st, "config", ctx);
  if (config != model.config())
    fail(Where{ctx, 0, "__metadata__.config"},
         "checkpoint was trained with " + config.dump() + ", not the requested " + model.config().dump());
  unpack(st, model, norm, ctx);
  for (auto* p : model.params()) {
    take(st, "adam.m." + p->name, p->m, p->shape(), ctx);
    take(st, "adam.v." + p->name, p->v, p->shape(), ctx);
  }
  return metadata_json(st, "state", ctx);
}

}  // namespace strider
