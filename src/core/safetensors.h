// safetensors files (huggingface/safetensors format): an 8-byte little-endian
// header length, a JSON header naming each tensor's dtype, shape and byte
// range, optional "__metadata__" string pairs, then the raw bytes. Files
// strider writes load with Python's `safetensors.numpy.load_file`; strider
// keeps its architecture config and normalization in the metadata and in
// tensors beside the weights, so a weights file describes itself.
#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace strider {

struct StTensor {
  std::string dtype;             // "F32", "F64", "I32", "I64", "U8"
  std::vector<int64_t> shape;    // C order
  std::vector<uint8_t> bytes;    // little-endian, size = count × dtype size

  int64_t count() const;
};

struct SafeTensors {
  std::map<std::string, StTensor> tensors;
  std::map<std::string, std::string> metadata;

  // Typed access; fails naming `context` and the tensor when it is missing,
  // has another dtype, or a shape other than `shape` (when given).
  std::vector<float> floats(const std::string& name, const std::string& context,
                            const std::vector<int64_t>& shape = {}) const;
  const std::string& meta(const std::string& key, const std::string& context) const;
};

StTensor st_float32(const float* values, std::vector<int64_t> shape);
StTensor st_float32(const std::vector<float>& values, std::vector<int64_t> shape);

// Writes atomically (temporary name, then rename).
void write_safetensors(const std::filesystem::path& path, const SafeTensors& file);
// Validates the header length, the JSON, dtypes, shapes and that the byte
// ranges tile the data exactly; errors name the file and the tensor.
SafeTensors read_safetensors(const std::filesystem::path& path);
// The header's metadata alone, with the same checks of the header; the
// tensors are not read (a model's training info without its megabytes).
std::map<std::string, std::string> read_safetensors_metadata(const std::filesystem::path& path);

}  // namespace strider
