// Ray-traced shading of an EmbreeScene: a key light with soft shadows (a sun
// of finite angular size), ambient occlusion under a sky dome, stratified
// (Latin-hypercube) anti-aliasing. Every pixel draws its random numbers from
// a seed of (x, y, frame seed), so an image is the same bytes on every run
// and any thread count. Tiles run in parallel with TBB.
#pragma once
#include <atomic>
#include <cstdint>
#include <vector>

#include "render/camera.h"
#include "render/embree_scene.h"
#include "render/image.h"

namespace strider {

struct RenderSettings {
  int width = 640, height = 360;
  int spp = 4;            // camera samples per pixel
  int ao_rays = 1;        // ambient-occlusion rays per camera sample
  float ao_distance = 1.5f;
  glm::vec3 sun_direction = glm::normalize(glm::vec3(-0.45f, 0.8f, 0.4f));  // towards the sun
  float sun_angle_deg = 2.5f;  // angular radius: soft shadow edges
  Colour sun_colour{1.45f, 1.38f, 1.25f};
  Colour sky_zenith{0.35f, 0.55f, 0.95f}, sky_horizon{0.85f, 0.9f, 1.0f};
  float sky_light = 0.55f;  // ambient strength from the sky dome
  float exposure = 1.0f;
  // Sun and AO directions from a per-pixel-shifted R2 sequence (even grain);
  // false: from each pixel's white-noise stream (speckle), for comparison.
  bool low_discrepancy = true;
};

// Rays the renderer traced, for the benchmark's raw-Embree comparison.
struct RayRecord {
  glm::vec3 origin, direction;
  float tfar;
  bool shadow;  // occlusion query (shadow / AO) rather than closest hit
};

struct RenderStats {
  uint64_t primary_rays = 0, shadow_rays = 0;
  uint64_t total() const { return primary_rays + shadow_rays; }
};

// Arbitrary output variables from one extra ray through each pixel's centre
// (so they are clean, unfiltered values, as compositors expect):
//   depth   distance along the camera's forward axis, metres; 1e10 for sky (Blender's convention)
//   normal  world-space shading normal, unit; 0 for sky
//   albedo  linear RGB surface colour; 0 for sky
//   id      the hit's object id (SceneDesc `id`: 0 ground and background, subjects 1, 2, ...)
struct AovImage {
  int width = 0, height = 0;
  std::vector<float> depth, normal, albedo;  // 1, 3, 3 floats per pixel
  std::vector<uint32_t> id;
  static constexpr float kSkyDepth = 1e10f;
};

// Renders one image. `record`, when given, receives every ray traced;
// `aovs`, when given, is filled (and sized) with the pixel-centre AOVs.
Image render_image(const EmbreeScene& scene, const Camera& camera, const RenderSettings& settings,
                   uint32_t frame_seed, RenderStats* stats = nullptr,
                   std::vector<RayRecord>* record = nullptr, AovImage* aovs = nullptr);

// Flush denormals to zero for this thread (reproducible floating point).
void set_flush_denormals();

}  // namespace strider
