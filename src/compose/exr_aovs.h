// One multi-channel OpenEXR per frame: the linear beauty pass and the AOVs,
// as compositors (Nuke, Blender's compositor, OpenImageIO's oiiotool) and
// numpy (via OpenImageIO's Python bindings) read them.
//   R G B                      linear beauty (not tone mapped), float
//   Z                          camera depth, metres (1e10 for sky)
//   N.X N.Y N.Z                world-space shading normal
//   albedo.R albedo.G albedo.B linear surface colour
//   id                         object id as a float (0 background, subjects 1, 2, ...)
// The header carries the camera the way compositors read it: OpenEXR's
// standard worldToCamera and worldToNDC (render/camera.h states their
// convention) and strider:verticalFov, degrees.
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/image.h"
#include "render/renderer.h"

namespace strider {

// Fails naming `path` when the sizes disagree or the file cannot be written; atomic.
void write_exr_aovs(const std::filesystem::path& path, const Image& beauty, const AovImage& aovs, const Camera& camera);

// Reads every channel of an EXR (for tests and tools): names and interleaved floats.
struct ExrChannels {
  int width = 0, height = 0;
  std::vector<std::string> names;
  std::vector<float> pixels;                                 // width * height * names.size()
  std::map<std::string, std::vector<float>> matrices;        // the 4x4 float attributes by name (row-major)
  std::map<std::string, float> floats;                       // the float attributes by name
  float at(int x, int y, const std::string& channel) const;  // fails on an unknown channel
};
ExrChannels read_exr_channels(const std::filesystem::path& path);

}  // namespace strider
