// NumPy .npy arrays and .npz archives (libzip), so every array strider writes
// opens with numpy.load and every official SMPL/AMASS .npz reads back.
#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace strider {

// One array: a NumPy dtype string ('<f4', '<f8', '<i4', '<i8', '|u1', '|b1',
// '<U8', ...), a C-order shape and the raw little-endian bytes.
struct NpyArray {
  std::string dtype;
  std::vector<size_t> shape;
  std::vector<uint8_t> bytes;

  size_t size() const;  // element count
  // Values converted to double (numeric dtypes only; fails otherwise).
  std::vector<double> to_doubles(const std::string& context) const;
  // The string of a 0-d or 1-element unicode/bytes array.
  std::string to_string(const std::string& context) const;
};

NpyArray npy_float32(const std::vector<float>& values, std::vector<size_t> shape);
NpyArray npy_float64(const std::vector<double>& values, std::vector<size_t> shape);
NpyArray npy_int32(const std::vector<int32_t>& values, std::vector<size_t> shape);
NpyArray npy_uint8(const std::vector<uint8_t>& values, std::vector<size_t> shape);
NpyArray npy_scalar(double value);              // 0-d '<f8'
NpyArray npy_string(const std::string& value);  // 0-d '<Un' (UTF-32, ASCII content)

std::string encode_npy(const NpyArray& array);
// `context` names the file/entry in errors.
NpyArray decode_npy(const std::vector<uint8_t>& bytes, const std::string& context);

using NpzArchive = std::map<std::string, NpyArray>;  // key without ".npy"

// Writes atomically; `compress` uses deflate like numpy.savez_compressed.
// Entries carry a fixed timestamp, so equal arrays give equal bytes.
void write_npz(const std::filesystem::path& path, const NpzArchive& arrays, bool compress = false);
NpzArchive read_npz(const std::filesystem::path& path);

}  // namespace strider
