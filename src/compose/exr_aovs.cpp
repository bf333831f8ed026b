#include "compose/exr_aovs.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>

#include "core/error.h"
#include "core/files.h"

namespace strider {

void write_exr_aovs(const std::filesystem::path& path, const Image& beauty, const AovImage& aovs, const Camera& camera) {
  if (beauty.width != aovs.width || beauty.height != aovs.height)
    fail({path.string()}, "AOVs are " + std::to_string(aovs.width) + "x" + std::to_string(aovs.height) +
                              " but the beauty pass is " + std::to_string(beauty.width) + "x" + std::to_string(beauty.height));
  const std::vector<std::string> names = {"R", "G", "B", "Z", "N.X", "N.Y", "N.Z", "albedo.R", "albedo.G", "albedo.B", "id"};
  const size_t nc = names.size(), n = size_t(beauty.width) * size_t(beauty.height);
  std::vector<float> px(n * nc);
  for (size_t i = 0; i < n; ++i) {
    float* o = &px[i * nc];
    for (int c = 0; c < 3; ++c) {
      o[c] = beauty.rgb[3 * i + size_t(c)];
      o[4 + c] = aovs.normal[3 * i + size_t(c)];
      o[7 + c] = aovs.albedo[3 * i + size_t(c)];
    }
    o[3] = aovs.depth[i];
    o[10] = float(aovs.id[i]);
  }
  AtomicOutput out(path);
  auto writer = OIIO::ImageOutput::create(out.temp().string());
  if (!writer) fail({path.string()}, "no EXR writer: " + OIIO::geterror());
  OIIO::ImageSpec spec(beauty.width, beauty.height, int(nc), OIIO::TypeDesc::FLOAT);
  spec.channelnames = names;
  spec.z_channel = 3;
  spec.attribute("compression", "zip");
  spec.attribute("Software", "strider");
  // No write time in the header: the same frame must be the same bytes (goldens, batch shards).
  spec.attribute("DateTime", "");
  // By their OpenEXR names: OpenImageIO passes them through as m44f.
  const ExrCameraMatrices m = exr_camera_matrices(camera, beauty.width, beauty.height);
  spec.attribute("worldToCamera", OIIO::TypeMatrix44, m.world_to_camera.data());
  spec.attribute("worldToNDC", OIIO::TypeMatrix44, m.world_to_ndc.data());
  spec.attribute("strider:verticalFov", camera.vfov_deg);
  if (!writer->open(out.temp().string(), spec) || !writer->write_image(OIIO::TypeDesc::FLOAT, px.data()) || !writer->close())
    fail({path.string()}, "cannot write EXR: " + writer->geterror());
  out.commit();
}

float ExrChannels::at(int x, int y, const std::string& channel) const {
  auto it = std::find(names.begin(), names.end(), channel);
  if (it == names.end()) fail("EXR has no channel '" + channel + "'");
  return pixels[(size_t(y) * size_t(width) + size_t(x)) * names.size() + size_t(it - names.begin())];
}

ExrChannels read_exr_channels(const std::filesystem::path& path) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) fail({path.string()}, "cannot read image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  ExrChannels e;
  e.width = spec.width;
  e.height = spec.height;
  e.names = spec.channelnames;
  for (const OIIO::ParamValue& p : spec.extra_attribs) {
    if (p.type() == OIIO::TypeMatrix44) {
      const float* v = static_cast<const float*>(p.data());
      e.matrices[p.name().string()] = std::vector<float>(v, v + 16);
    } else if (p.type() == OIIO::TypeFloat) {
      e.floats[p.name().string()] = p.get_float();
    }
  }
  e.pixels.resize(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, e.pixels.data()))
    fail({path.string()}, "cannot decode image: " + in->geterror());
  return e;
}

}  // namespace strider
