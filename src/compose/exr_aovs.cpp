#include "compose/exr_aovs.h"

#include <algorithm>

#include "compose/image_module.h"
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
  const ImageModule& io = image_module();
  AtomicOutput out(path);
  ImageData im;
  im.width = beauty.width, im.height = beauty.height, im.channels = int(nc);
  im.f32 = std::move(px);
  im.channel_names = names;
  im.z_channel = 3;
  im.strings["compression"] = "zip";
  im.strings["Software"] = "strider";
  // No write time in the header: the same frame must be the same bytes (goldens, batch shards).
  im.strings["DateTime"] = "";
  // By their OpenEXR names: OpenImageIO passes them through as m44f.
  const ExrCameraMatrices m = exr_camera_matrices(camera, beauty.width, beauty.height);
  im.matrices["worldToCamera"] = std::vector<float>(m.world_to_camera.begin(), m.world_to_camera.end());
  im.matrices["worldToNDC"] = std::vector<float>(m.world_to_ndc.begin(), m.world_to_ndc.end());
  im.floats["strider:verticalFov"] = camera.vfov_deg;
  const std::string error = io.write(out.temp().string(), im);
  if (!error.empty()) fail({path.string()}, error);
  out.commit();
}

float ExrChannels::at(int x, int y, const std::string& channel) const {
  auto it = std::find(names.begin(), names.end(), channel);
  if (it == names.end()) fail("EXR has no channel '" + channel + "'");
  return pixels[(size_t(y) * size_t(width) + size_t(x)) * names.size() + size_t(it - names.begin())];
}

ExrChannels read_exr_channels(const std::filesystem::path& path) {
  ImageData im;
  const std::string error = image_module().read(path.string(), true, im);
  if (!error.empty()) fail({path.string()}, error);
  ExrChannels e;
  e.width = im.width;
  e.height = im.height;
  e.names = std::move(im.channel_names);
  e.matrices = std::move(im.matrices);
  e.floats = std::move(im.floats);
  e.pixels = std::move(im.f32);
  return e;
}

}  // namespace strider
