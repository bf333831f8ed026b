#include "compose/picture.h"

#include <algorithm>

#include "compose/image_module.h"
#include "core/error.h"
#include "core/files.h"

namespace strider {

Picture to_picture(const Image& image, float exposure) {
  Picture p;
  p.width = image.width;
  p.height = image.height;
  p.rgb = to_srgb8(image, exposure);
  return p;
}

void write_picture(const std::filesystem::path& path, const Picture& pic) {
  const ImageModule& io = image_module();
  AtomicOutput out(path);
  ImageData im;
  im.width = pic.width, im.height = pic.height, im.channels = 3;
  im.u8 = pic.rgb;
  // zlib level 3: about twice as fast as the default 6, for files some 15% larger.
  im.ints["png:compressionLevel"] = 3;
  const std::string error = io.write(out.temp().string(), im);
  if (!error.empty()) fail({path.string()}, error);
  out.commit();
}

Picture read_picture(const std::filesystem::path& path) {
  require_regular_file(path);
  ImageData im;
  const std::string error = image_module().read(path.string(), false, im);
  if (!error.empty()) fail({path.string()}, error);
  Picture pic(im.width, im.height);
  for (size_t i = 0; i < size_t(im.width) * im.height; ++i)
    for (int c = 0; c < 3; ++c) pic.rgb[i * 3 + c] = im.u8[i * im.channels + std::min(c, im.channels - 1)];
  return pic;
}

Picture resize_picture(const Picture& pic, int width, int height) {
  Picture out(width, height);
  const std::string error = image_module().resize_rgb8(pic.rgb.data(), pic.width, pic.height, width, height, out.rgb.data());
  if (!error.empty()) fail(error);
  return out;
}

void paste(Picture& dst, const Picture& src, int x0, int y0) {
  for (int y = 0; y < src.height; ++y) {
    int dy = y0 + y;
    if (dy < 0 || dy >= dst.height) continue;
    for (int x = 0; x < src.width; ++x) {
      int dx = x0 + x;
      if (dx < 0 || dx >= dst.width) continue;
      std::copy_n(src.at(x, y), 3, dst.at(dx, dy));
    }
  }
}

void fill_rect(Picture& dst, int x0, int y0, int w, int h, const uint8_t rgb[3]) {
  for (int y = std::max(y0, 0); y < std::min(y0 + h, dst.height); ++y)
    for (int x = std::max(x0, 0); x < std::min(x0 + w, dst.width); ++x) std::copy_n(rgb, 3, dst.at(x, y));
}

std::string label_font_path() { return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"; }

bool draw_text(Picture& dst, int x, int y, const std::string& text, int size, const uint8_t rgb[3]) {
  std::error_code ec;
  if (!std::filesystem::exists(label_font_path(), ec)) return false;
  const float colour[3] = {rgb[0] / 255.0f, rgb[1] / 255.0f, rgb[2] / 255.0f};
  return image_module().draw_text(dst.rgb.data(), dst.width, dst.height, x, y, text, size, label_font_path(), colour);
}

}  // namespace strider
