// 8-bit sRGB pictures: what the compositor arranges and the PNG writer saves.
// Reading and writing go through OpenImageIO, loaded with the first image
// (compose/image_module.h); writes are atomic.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "render/image.h"

namespace strider {

struct Picture {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // sRGB, RGB interleaved, row-major

  Picture() = default;
  Picture(int w, int h, uint8_t fill = 0) : width(w), height(h), rgb(size_t(w) * size_t(h) * 3, fill) {}
  uint8_t* at(int x, int y) { return rgb.data() + (size_t(y) * width + x) * 3; }
  const uint8_t* at(int x, int y) const { return rgb.data() + (size_t(y) * width + x) * 3; }
};

Picture to_picture(const Image& image, float exposure = 1.0f);
void write_picture(const std::filesystem::path& path, const Picture& picture);  // by extension (.png, .jpg, .tif, ...)
Picture read_picture(const std::filesystem::path& path);
Picture resize_picture(const Picture& picture, int width, int height);
// Copies `src` into `dst` with its top-left corner at (x, y), clipped.
void paste(Picture& dst, const Picture& src, int x, int y);
void fill_rect(Picture& dst, int x, int y, int w, int h, const uint8_t rgb[3]);

// Draws text with the DejaVu Sans font (fonts-dejavu-core) at baseline (x, y).
// Returns false (and draws nothing) when the font is missing.
bool draw_text(Picture& dst, int x, int y, const std::string& text, int size, const uint8_t rgb[3]);
std::string label_font_path();

}  // namespace strider
