#include "compose/picture.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>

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
  AtomicOutput out(path);
  auto writer = OIIO::ImageOutput::create(out.temp().string());
  if (!writer) fail({path.string()}, "no image writer for this extension: " + OIIO::geterror());
  OIIO::ImageSpec spec(pic.width, pic.height, 3, OIIO::TypeDesc::UINT8);
  // zlib level 3: 2.2x faster than the default 6 for 15% larger files (a 1920x360 frame: 39 vs 84 ms).
  spec.attribute("png:compressionLevel", 3);
  if (!writer->open(out.temp().string(), spec) || !writer->write_image(OIIO::TypeDesc::UINT8, pic.rgb.data()) || !writer->close())
    fail({path.string()}, "cannot write image: " + writer->geterror());
  out.commit();
}

Picture read_picture(const std::filesystem::path& path) {
  require_regular_file(path);
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) fail({path.string()}, "cannot read image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  Picture pic(spec.width, spec.height);
  std::vector<uint8_t> all(size_t(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, all.data()))
    fail({path.string()}, "cannot decode image: " + in->geterror());
  for (size_t i = 0; i < size_t(spec.width) * spec.height; ++i)
    for (int c = 0; c < 3; ++c) pic.rgb[i * 3 + c] = all[i * spec.nchannels + std::min(c, spec.nchannels - 1)];
  return pic;
}

Picture resize_picture(const Picture& pic, int width, int height) {
  OIIO::ImageSpec spec(pic.width, pic.height, 3, OIIO::TypeDesc::UINT8);
  OIIO::ImageBuf src(spec, const_cast<uint8_t*>(pic.rgb.data()));
  OIIO::ImageBuf dst = OIIO::ImageBufAlgo::resize(src, "", 0, OIIO::ROI(0, width, 0, height, 0, 1, 0, 3), 1);
  Picture out(width, height);
  dst.get_pixels(OIIO::ROI(0, width, 0, height, 0, 1, 0, 3), OIIO::TypeDesc::UINT8, out.rgb.data());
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
  OIIO::ImageSpec spec(dst.width, dst.height, 3, OIIO::TypeDesc::UINT8);
  OIIO::ImageBuf buf(spec, dst.rgb.data());
  float colour[3] = {rgb[0] / 255.0f, rgb[1] / 255.0f, rgb[2] / 255.0f};
  return OIIO::ImageBufAlgo::render_text(buf, x, y, text, size, label_font_path(), colour);
}

}  // namespace strider
