#include "render/image.h"

#include <algorithm>
#include <cmath>

namespace strider {
namespace {

// Narkowicz's ACES fit: keeps mid-tones, rolls highlights off smoothly.
float filmic(float x) {
  const float a = 2.51f, b = 0.03f, c = 2.43f, d = 0.59f, e = 0.14f;
  return std::clamp((x * (a * x + b)) / (x * (c * x + d) + e), 0.0f, 1.0f);
}

}  // namespace

float srgb_encode(float v) { return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f; }

std::vector<uint8_t> to_srgb8(const Image& image, float exposure) {
  std::vector<uint8_t> out(image.rgb.size());
  for (size_t i = 0; i < image.rgb.size(); ++i) {
    float v = srgb_encode(filmic(std::max(image.rgb[i], 0.0f) * exposure));
    out[i] = uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  }
  return out;
}

}  // namespace strider
