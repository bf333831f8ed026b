#include "render/camera.h"

#include <algorithm>
#include <cmath>

namespace strider {

CameraRays::CameraRays(const Camera& c, int width, int height)
    : eye(c.eye), inv_width(1.0f / float(width)), inv_height(1.0f / float(height)) {
  forward = glm::normalize(c.target - c.eye);
  glm::vec3 r = glm::normalize(glm::cross(forward, c.up));
  glm::vec3 u = glm::cross(r, forward);
  float tan_half = std::tan(glm::radians(c.vfov_deg) * 0.5f);
  right = r * (tan_half * float(width) / float(height));
  up = u * tan_half;
}

Ray CameraRays::at(float px, float py) const {
  float sx = 2.0f * px * inv_width - 1.0f;
  float sy = 1.0f - 2.0f * py * inv_height;
  return {eye, glm::normalize(forward + sx * right + sy * up)};
}

ExrCameraMatrices exr_camera_matrices(const Camera& c, int width, int height) {
  const CameraRays rays(c, width, height);
  const glm::vec3 r = glm::normalize(rays.right), u = glm::normalize(rays.up), f = rays.forward;
  const float sx = glm::length(rays.right), sy = glm::length(rays.up);  // tan(fov/2) · aspect, tan(fov/2)
  ExrCameraMatrices m;
  // Columns are the camera axes: p · M = (r·(p − eye), u·(p − eye), f·(p − eye)).
  const glm::vec3 axes[3] = {r, u, f};
  for (int k = 0; k < 3; ++k) {
    for (int i = 0; i < 3; ++i) m.world_to_camera[size_t(4 * i + k)] = axes[k][i];
    m.world_to_camera[size_t(12 + k)] = -glm::dot(axes[k], c.eye);
  }
  m.world_to_camera[15] = 1;
  // Camera (x, y, z) → (x / (2 sx) + z / 2, −y / (2 sy) + z / 2, z, z): after
  // the divide by w = z, ((x / (z sx) + 1) / 2, (1 − y / (z sy)) / 2), which
  // inverts CameraRays::at.
  const float proj[16] = {0.5f / sx, 0, 0, 0, 0, -0.5f / sy, 0, 0, 0.5f, 0.5f, 1, 1, 0, 0, 0, 0};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      float v = 0;
      for (int k = 0; k < 4; ++k) v += m.world_to_camera[size_t(4 * i + k)] * proj[4 * k + j];
      m.world_to_ndc[size_t(4 * i + j)] = v;
    }
  return m;
}

Camera frame_box(const glm::vec3& lo, const glm::vec3& hi, float aspect) {
  Camera c;
  glm::vec3 centre = 0.5f * (lo + hi);
  float radius = std::max(0.5f * glm::length(hi - lo), 1.0f);
  float fov = glm::radians(c.vfov_deg);
  float fit = std::min(fov, 2 * std::atan(std::tan(fov / 2) * aspect));
  float distance = radius / std::sin(fit / 2) * 1.05f;
  // From the front-left, a little above: the conventional motion-figure view.
  glm::vec3 dir = glm::normalize(glm::vec3(0.5f, 0.45f, 0.75f));
  c.target = centre;
  c.eye = centre + dir * distance;
  return c;
}

std::vector<Camera> follow_cameras(const std::vector<glm::vec3>& targets, double fps, float distance,
                                   float height, float azimuth_deg, float smoothing_s) {
  std::vector<Camera> out;
  if (targets.empty()) return out;
  // Critically damped spring (Kelly's closed form), per axis, starting at rest on the target.
  glm::vec3 pos = targets[0], vel(0.0f);
  float omega = 2.0f / std::max(smoothing_s, 1e-3f);
  float dt = float(1.0 / fps);
  float az = glm::radians(azimuth_deg);
  glm::vec3 offset(std::sin(az) * distance, height, std::cos(az) * distance);
  for (const glm::vec3& t : targets) {
    float x = omega * dt;
    float e = 1.0f / (1.0f + x + 0.48f * x * x + 0.235f * x * x * x);
    glm::vec3 change = pos - t;
    glm::vec3 temp = (vel + omega * change) * dt;
    vel = (vel - omega * temp) * e;
    pos = t + (change + temp) * e;
    Camera c;
    c.target = glm::vec3(pos.x, 0.85f, pos.z);
    c.eye = c.target + offset;
    out.push_back(c);
  }
  return out;
}

}  // namespace strider
