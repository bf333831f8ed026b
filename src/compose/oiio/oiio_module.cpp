// strider's image module: the table of compose/image_module.h over
// OpenImageIO, built as libstrider_oiio.so and loaded on first use. Only
// this file includes OpenImageIO; it knows nothing else of strider.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include "compose/image_module.h"

namespace strider {
namespace {

std::string write_image(const std::string& path, const ImageData& im) {
  auto writer = OIIO::ImageOutput::create(path);
  if (!writer) return "no image writer for this extension: " + OIIO::geterror();
  const bool is_float = !im.f32.empty();
  OIIO::ImageSpec spec(im.width, im.height, im.channels, is_float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
  if (!im.channel_names.empty()) spec.channelnames = im.channel_names;
  if (im.z_channel >= 0) spec.z_channel = im.z_channel;
  for (const auto& [name, value] : im.strings) spec.attribute(name, value);
  for (const auto& [name, value] : im.ints) spec.attribute(name, value);
  for (const auto& [name, value] : im.floats) spec.attribute(name, value);
  for (const auto& [name, value] : im.matrices) spec.attribute(name, OIIO::TypeMatrix44, value.data());
  const void* pixels = is_float ? static_cast<const void*>(im.f32.data()) : static_cast<const void*>(im.u8.data());
  if (!writer->open(path, spec) || !writer->write_image(spec.format, pixels) || !writer->close())
    return "cannot write image: " + writer->geterror();
  return "";
}

std::string read_image(const std::string& path, bool as_float, ImageData& im) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return "cannot read image: " + OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  im = ImageData{};
  im.width = spec.width;
  im.height = spec.height;
  im.channels = spec.nchannels;
  im.channel_names = spec.channelnames;
  im.z_channel = spec.z_channel;
  for (const OIIO::ParamValue& p : spec.extra_attribs) {
    if (p.type() == OIIO::TypeMatrix44) {
      const float* v = static_cast<const float*>(p.data());
      im.matrices[p.name().string()] = std::vector<float>(v, v + 16);
    } else if (p.type() == OIIO::TypeFloat) {
      im.floats[p.name().string()] = p.get_float();
    }
  }
  const size_t n = size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels);
  bool ok;
  if (as_float) {
    im.f32.resize(n);
    ok = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, im.f32.data());
  } else {
    im.u8.resize(n);
    ok = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, im.u8.data());
  }
  if (!ok) return "cannot decode image: " + in->geterror();
  return "";
}

std::string resize_rgb8(const uint8_t* rgb, int width, int height, int to_width, int to_height, uint8_t* out) {
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  OIIO::ImageBuf src(spec, const_cast<uint8_t*>(rgb));
  const OIIO::ROI roi(0, to_width, 0, to_height, 0, 1, 0, 3);
  OIIO::ImageBuf dst = OIIO::ImageBufAlgo::resize(src, "", 0, roi, 1);
  if (!dst.get_pixels(roi, OIIO::TypeDesc::UINT8, out)) return "cannot resize: " + dst.geterror();
  return "";
}

bool draw_text(uint8_t* rgb, int width, int height, int x, int y, const std::string& text, int size, const std::string& font_path,
               const float colour[3]) {
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  OIIO::ImageBuf buf(spec, rgb);
  return OIIO::ImageBufAlgo::render_text(buf, x, y, text, size, font_path, OIIO::cspan<float>(colour, 3));
}

const ImageModule kModule{kImageModuleAbi, OIIO_VERSION_STRING, write_image, read_image, resize_rgb8, draw_text};

}  // namespace
}  // namespace strider

extern "C" __attribute__((visibility("default"))) const strider::ImageModule* strider_image_module() { return &strider::kModule; }
