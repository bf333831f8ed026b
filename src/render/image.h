// A linear-RGB float image and its conversion to 8-bit sRGB.
#pragma once
#include <cstdint>
#include <vector>

#include "render/scene.h"

namespace strider {

struct Image {
  int width = 0, height = 0;
  std::vector<float> rgb;  // linear, row-major, 3 floats per pixel

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(size_t(w) * size_t(h) * 3, 0.0f) {}
  float* at(int x, int y) { return rgb.data() + (size_t(y) * width + x) * 3; }
  const float* at(int x, int y) const { return rgb.data() + (size_t(y) * width + x) * 3; }
};

// Tone maps (exposure, then a filmic shoulder) and encodes to sRGB bytes, RGB interleaved.
std::vector<uint8_t> to_srgb8(const Image& image, float exposure = 1.0f);
// The sRGB transfer function of a linear value in [0, 1] (the one place it is written).
float srgb_encode(float linear);

}  // namespace strider
