// Pinhole cameras, and the two placements `strider view` offers: a fixed
// camera that frames the whole motion, and a follow camera that tracks the
// character with a critically damped spring (no jitter from the gait).
#pragma once
#include <glm/glm.hpp>
#include <vector>

namespace strider {

struct Camera {
  glm::vec3 eye{0, 1.6f, -4}, target{0, 1, 0}, up{0, 1, 0};
  float vfov_deg = 40;
};

struct Ray {
  glm::vec3 origin, direction;  // direction is unit length
};

// The camera's basis precomputed for an image size, so a ray costs a few
// multiply-adds (it is built once per frame, not once per sample).
struct CameraRays {
  CameraRays(const Camera& camera, int width, int height);
  // Ray through the image point (px, py) in pixels (0,0 top-left).
  Ray at(float px, float py) const;
  glm::vec3 eye, forward, right, up;  // right and up scaled to the image plane at distance 1
  float inv_width, inv_height;
};


// A camera looking at the box [lo, hi] (metres) from a 3/4 front view so the
// whole box fits the frame at the given aspect.
Camera frame_box(const glm::vec3& lo, const glm::vec3& hi, float aspect);

// One camera per frame following `targets` (e.g. the hips each frame) from
// a fixed offset, smoothed with a critically damped spring of the given
// time constant (seconds). Deterministic: depends only on the inputs.
std::vector<Camera> follow_cameras(const std::vector<glm::vec3>& targets, double fps,
                                   float distance = 3.4f, float height = 0.8f,
                                   float azimuth_deg = 30, float smoothing_s = 0.5f);

}  // namespace strider
