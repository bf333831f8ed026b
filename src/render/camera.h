// Pinhole cameras, and the two placements `strider view` offers: a fixed
// camera that frames the whole motion, and a follow camera that tracks the
// character with a critically damped spring (no jitter from the gait).
#pragma once
#include <array>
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


// The camera as OpenEXR's standard attributes state it, for compositors to
// reproject Z and normals (Nuke, Blender). Imath's convention: row vectors,
// p' = p · M, stored row-major (m[4 * row + col]), translation in row 3.
//   worldToCamera: to a left-handed camera space, +x right and +y up in the
//     image, +z along the view (points in front have z > 0)
//   worldToNDC: then to the image plane, (0, 0) the top-left and (1, 1) the
//     bottom-right corner, after dividing by w (z is to be discarded)
// A point the ray through pixel (px, py) hits lands at (px / W, py / H).
struct ExrCameraMatrices {
  std::array<float, 16> world_to_camera{}, world_to_ndc{};
};
ExrCameraMatrices exr_camera_matrices(const Camera& camera, int width, int height);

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
