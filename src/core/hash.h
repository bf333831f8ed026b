// SHA-256 of bytes and files, for the shot sidecar (shot.json) and for the
// batch runner's "is this output up to date" check. FIPS 180-4, no
// dependency; tested against the standard's vectors.
#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace strider {

class Sha256 {
 public:
  Sha256();
  void update(std::string_view bytes);
  std::array<uint8_t, 32> digest();  // finishes: call once
  std::string hex();                 // digest() as 64 lowercase hex digits

 private:
  void block(const uint8_t* p);
  uint32_t h_[8];
  uint8_t buf_[64];
  size_t used_ = 0;
  uint64_t length_ = 0;
};

std::string sha256_hex(std::string_view bytes);
// Fails naming the file when it cannot be read.
std::string sha256_file(const std::filesystem::path& path);

}  // namespace strider
