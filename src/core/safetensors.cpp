#include "core/safetensors.h"

#include <cmath>
#include <algorithm>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/text.h"
#include "core/files.h"

namespace strider {

namespace {

int64_t dtype_size(const std::string& dtype) {
  if (dtype == "F32" || dtype == "I32") return 4;
  if (dtype == "F64" || dtype == "I64") return 8;
  if (dtype == "U8" || dtype == "I8" || dtype == "BOOL") return 1;
  if (dtype == "F16" || dtype == "BF16" || dtype == "I16") return 2;
  return 0;
}

}  // namespace

int64_t StTensor::count() const {
  int64_t n = 1;
  for (int64_t s : shape) n *= s;
  return n;
}

std::vector<float> SafeTensors::floats(const std::string& name, const std::string& context, const std::vector<int64_t>& expect) const {
  auto it = tensors.find(name);
  if (it == tensors.end()) fail(Where{context, 0, name}, "tensor missing");
  const StTensor& t = it->second;
  if (!expect.empty() && t.shape != expect) {
    std::string want, got;
    for (auto s : expect) want += (want.empty() ? "" : ",") + std::to_string(s);
    for (auto s : t.shape) got += (got.empty() ? "" : ",") + std::to_string(s);
    fail(Where{context, 0, name}, "expected shape (" + want + "), found (" + got + ")");
  }
  std::vector<float> out(size_t(t.count()));
  if (t.dtype == "F32") {
    std::memcpy(out.data(), t.bytes.data(), out.size() * 4);
  } else if (t.dtype == "F64") {
    for (size_t i = 0; i < out.size(); ++i) {
      double v;
      std::memcpy(&v, t.bytes.data() + 8 * i, 8);
      out[i] = float(v);
    }
  } else {
    fail(Where{context, 0, name}, "expected dtype F32 or F64, found " + t.dtype);
  }
  // A NaN or infinite weight turns every output it touches into NaN; the
  // place to say so is here, naming the tensor, not a NaN body frames later.
  for (size_t i = 0; i < out.size(); ++i)
    if (!std::isfinite(out[i]))
      fail(Where{context, 0, name}, "value " + std::to_string(i) + " of " + std::to_string(out.size()) + " is " +
                                        (std::isnan(out[i]) ? "NaN" : "infinite") +
                                        ": the weights are damaged (retrain, or restore the file)");
  return out;
}

const std::string& SafeTensors::meta(const std::string& key, const std::string& context) const {
  auto it = metadata.find(key);
  if (it == metadata.end()) fail(Where{context, 0, "__metadata__." + key}, "missing");
  return it->second;
}

StTensor st_float32(const float* values, std::vector<int64_t> shape) {
  StTensor t{"F32", std::move(shape), {}};
  t.bytes.resize(size_t(t.count()) * 4);
  if (!t.bytes.empty()) std::memcpy(t.bytes.data(), values, t.bytes.size());
  return t;
}

StTensor st_float32(const std::vector<float>& values, std::vector<int64_t> shape) {
  StTensor t = st_float32(values.data(), std::move(shape));
  if (int64_t(values.size()) != t.count()) fail("st_float32: value count does not match the shape");
  return t;
}

void write_safetensors(const std::filesystem::path& path, const SafeTensors& file) {
  nlohmann::ordered_json header = nlohmann::ordered_json::object();
  if (!file.metadata.empty()) {
    nlohmann::ordered_json meta = nlohmann::ordered_json::object();
    for (auto& [k, v] : file.metadata) meta[k] = v;
    header["__metadata__"] = meta;
  }
  uint64_t offset = 0;
  for (auto& [name, t] : file.tensors) {
    if (int64_t(t.bytes.size()) != t.count() * dtype_size(t.dtype))
      fail(Where{path.string(), 0, name}, "byte count does not match dtype and shape");
    header[name] = {{"dtype", t.dtype}, {"shape", t.shape}, {"data_offsets", {offset, offset + t.bytes.size()}}};
    offset += t.bytes.size();
  }
  std::string json = header.dump();
  while ((json.size() + 8) % 8 != 0) json += ' ';  // align the data to 8 bytes
  std::string out(8, '\0');
  uint64_t n = json.size();
  for (int i = 0; i < 8; ++i) out[size_t(i)] = char((n >> (8 * i)) & 0xff);
  out += json;
  out.reserve(out.size() + offset);
  for (auto& [name, t] : file.tensors) out.append(reinterpret_cast<const char*>(t.bytes.data()), t.bytes.size());
  write_file_atomic(path, out);
}

namespace {

// The header's length from the file's first 8 bytes, checked against the
// `file_size` bytes the file has.
uint64_t header_length(const std::string& ctx, const char* first8, uint64_t file_size) {
  if (file_size < 8) fail(Where{ctx, 0, "header"}, "file shorter than the 8-byte header length");
  uint64_t n = 0;
  for (int i = 0; i < 8; ++i) n |= uint64_t(uint8_t(first8[i])) << (8 * i);
  if (n > file_size - 8 || n > (100u << 20)) fail(Where{ctx, 0, "header"}, "header length " + std::to_string(n) + " exceeds the file");
  return n;
}

nlohmann::json parse_header(const std::string& ctx, const char* json, uint64_t n) {
  nlohmann::json header;
  try {
    header = nlohmann::json::parse(json, json + n);
  } catch (const std::exception& e) {
    fail(Where{ctx, 0, "header"}, "invalid JSON: " + json_message(e));
  }
  if (!header.is_object()) fail(Where{ctx, 0, "header"}, "expected a JSON object");
  return header;
}

std::map<std::string, std::string> metadata_of(const std::string& ctx, const nlohmann::json& header) {
  std::map<std::string, std::string> metadata;
  auto it = header.find("__metadata__");
  if (it == header.end()) return metadata;
  if (!it->is_object()) fail(Where{ctx, 0, "__metadata__"}, "expected an object of strings");
  for (auto& [k, v] : it->items()) {
    if (!v.is_string()) fail(Where{ctx, 0, "__metadata__." + k}, "expected a string");
    metadata[k] = v.get<std::string>();
  }
  return metadata;
}

}  // namespace

std::map<std::string, std::string> read_safetensors_metadata(const std::filesystem::path& path) {
  const std::string ctx = path.string();
  require_regular_file(path);
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  const uint64_t size = std::filesystem::file_size(path, ec);
  if (!in || ec) fail({ctx}, "cannot open for reading");
  char first8[8] = {};
  in.read(first8, std::streamsize(std::min<uint64_t>(size, 8)));
  const uint64_t n = header_length(ctx, first8, size);
  std::string json(n, '\0');
  if (!in.read(json.data(), std::streamsize(n))) fail({ctx}, "cannot read the header");
  return metadata_of(ctx, parse_header(ctx, json.data(), n));
}

SafeTensors read_safetensors(const std::filesystem::path& path) {
  const std::string ctx = path.string();
  std::string raw = read_file(path);
  const uint64_t n = header_length(ctx, raw.data(), raw.size());
  const nlohmann::json header = parse_header(ctx, raw.data() + 8, n);
  const uint64_t data_size = raw.size() - 8 - n;
  const char* data = raw.data() + 8 + n;
  SafeTensors file;
  file.metadata = metadata_of(ctx, header);
  uint64_t covered = 0;
  for (auto& [name, entry] : header.items()) {
    if (name == "__metadata__") continue;
    try {
      StTensor t;
      t.dtype = entry.at("dtype").get<std::string>();
      t.shape = entry.at("shape").get<std::vector<int64_t>>();
      auto off = entry.at("data_offsets").get<std::vector<uint64_t>>();
      if (dtype_size(t.dtype) == 0) fail(Where{ctx, 0, name}, "unknown dtype " + t.dtype);
      for (int64_t s : t.shape)
        if (s < 0) fail(Where{ctx, 0, name}, "negative dimension");
      if (off.size() != 2 || off[0] > off[1] || off[1] > data_size) fail(Where{ctx, 0, name}, "data_offsets outside the data section");
      if (int64_t(off[1] - off[0]) != t.count() * dtype_size(t.dtype))
        fail(Where{ctx, 0, name}, "byte range does not match dtype and shape");
      t.bytes.assign(data + off[0], data + off[1]);
      covered += off[1] - off[0];
      file.tensors[name] = std::move(t);
    } catch (const nlohmann::json::exception& e) {
      fail(Where{ctx, 0, name}, "expected dtype, shape and data_offsets: " + json_message(e));
    }
  }
  if (covered != data_size) fail(Where{ctx, 0, "data"}, "tensors do not tile the data section (overlap or gaps)");
  return file;
}

}  // namespace strider
