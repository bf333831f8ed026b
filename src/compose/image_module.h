// What strider asks of OpenImageIO, as one table of functions in a module of
// its own (oiio/oiio_module.cpp, built as libstrider_oiio.so) that is loaded
// with dlopen the first time an image is read or written. OpenImageIO brings
// some 260 shared libraries; a command that writes no image (control, synth,
// features, export, metrics, ...) never loads them and starts in milliseconds.
//
// The table speaks plain buffers and returns its errors as text, so no
// exception and no strider type crosses the boundary: picture.cpp and
// exr_aovs.cpp keep the atomic writes and the located errors. Loader and
// module are built together from this header; kImageModuleAbi guards a
// stale module left in a build folder.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace strider {

inline constexpr int kImageModuleAbi = 1;

// The interleaved pixels and attributes of one image (8-bit or float).
struct ImageData {
  int width = 0, height = 0, channels = 0;
  std::vector<uint8_t> u8;                             // for 8-bit images
  std::vector<float> f32;                              // for float images
  std::vector<std::string> channel_names;              // empty: OpenImageIO's defaults
  int z_channel = -1;                                  // the depth channel, or -1
  std::map<std::string, std::string> strings;          // string attributes ("compression", "Software", ...)
  std::map<std::string, int> ints;                     // int attributes ("png:compressionLevel")
  std::map<std::string, float> floats;                 // float attributes
  std::map<std::string, std::vector<float>> matrices;  // 4x4 float attributes, row-major
};

// Each function returns "" on success and the reason otherwise.
struct ImageModule {
  int abi = 0;
  const char* library_version = "";  // OpenImageIO's, as it was built against
  // Writes `image` to `path` in the format its extension names: u8 when
  // f32 is empty, else float.
  std::string (*write)(const std::string& path, const ImageData& image) = nullptr;
  // Reads every channel: as 8-bit (as_float false) or float, with the
  // float and 4x4 matrix attributes.
  std::string (*read)(const std::string& path, bool as_float, ImageData& image) = nullptr;
  // Resamples 8-bit RGB to width x height (OpenImageIO's default filter).
  std::string (*resize_rgb8)(const uint8_t* rgb, int width, int height, int to_width, int to_height, uint8_t* out) = nullptr;
  // Draws `text` with the font at `font_path` into 8-bit RGB, baseline (x, y).
  bool (*draw_text)(uint8_t* rgb, int width, int height, int x, int y, const std::string& text, int size, const std::string& font_path,
                    const float colour[3]) = nullptr;
};

// The module, loaded on first use (thread-safe); fails naming the file
// when it is missing or was built for another table.
const ImageModule& image_module();
// Where the module is looked for: beside the running executable, then
// where this build put it.
std::vector<std::string> image_module_candidates();

}  // namespace strider

// The one symbol the module exports.
extern "C" const strider::ImageModule* strider_image_module();
