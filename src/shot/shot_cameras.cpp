#include "shot/shot_cameras.h"

#include <algorithm>
#include <cmath>

namespace strider {

namespace {

// Joint positions of the subjects over frames [first, last], every other frame.
std::vector<glm::vec3> points_of(const PreparedSubjects& prepared, const std::vector<int>& subjects,
                                 const std::vector<glm::vec3>& offsets, int first, int last) {
  std::vector<glm::vec3> pts;
  for (size_t k = 0; k < subjects.size(); ++k) {
    const SubjectMotion& s = prepared.subjects[size_t(subjects[k])];
    for (int f = first; f <= last; f += 2)
      for (int j = 0; j < kJoints; ++j) {
        const Vec3& p = s.motion.at(subject_frame(s, f), j);
        pts.push_back(glm::vec3(float(p.x), float(p.y), float(p.z)) + offsets[k]);
      }
  }
  return pts;
}

// The main horizontal direction of the points (principal axis in x, z).
glm::vec3 main_axis(const std::vector<glm::vec3>& pts) {
  glm::vec2 mean(0.0f);
  for (auto& p : pts) mean += glm::vec2(p.x, p.z);
  mean /= float(std::max<size_t>(pts.size(), 1));
  float sxx = 0, sxz = 0, szz = 0;
  for (auto& p : pts) {
    glm::vec2 d = glm::vec2(p.x, p.z) - mean;
    sxx += d.x * d.x, sxz += d.x * d.y, szz += d.y * d.y;
  }
  float angle = 0.5f * std::atan2(2 * sxz, sxx - szz);
  return glm::vec3(std::cos(angle), 0, std::sin(angle));
}

}  // namespace

Camera view_framing(const std::vector<glm::vec3>& pts, const glm::vec3& towards_camera, float aspect) {
  Camera c;
  const glm::vec3 back = glm::normalize(towards_camera);
  const glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0, 1, 0), back));
  const glm::vec3 up = glm::cross(back, right);
  glm::vec3 lo(1e9f), hi(-1e9f);
  for (auto& p : pts) {
    glm::vec3 q(glm::dot(p, right), glm::dot(p, up), glm::dot(p, back));
    lo = glm::min(lo, q), hi = glm::max(hi, q);
  }
  if (pts.empty()) lo = hi = glm::vec3(0.0f);
  const glm::vec3 mid = 0.5f * (lo + hi);
  const glm::vec3 centre = right * mid.x + up * mid.y + back * mid.z;
  const float ty = std::tan(glm::radians(c.vfov_deg) / 2), tx = ty * aspect;
  float distance = 2.0f;
  for (auto& p : pts) {
    glm::vec3 d = p - centre;
    float x = std::abs(glm::dot(d, right)), y = std::abs(glm::dot(d, up)), z = glm::dot(d, back);
    distance = std::max({distance, z + x / tx, z + y / ty});
  }
  c.target = centre;
  c.eye = centre + back * (distance * 1.08f + 0.3f);
  return c;
}

Camera framing_camera(const PreparedSubjects& prepared, const std::vector<int>& subjects,
                      const std::vector<glm::vec3>& offsets, int first, int last, float aspect, float azimuth_deg) {
  std::vector<glm::vec3> pts = points_of(prepared, subjects, offsets, first, last);
  glm::vec3 a = main_axis(pts);
  glm::vec3 side(-a.z, 0, a.x);
  if (glm::dot(side, glm::vec3(0.5f, 0, 0.75f)) < 0) side = -side;  // the same side as strider's default view
  float az = glm::radians(azimuth_deg);
  glm::vec3 horizontal = side * std::cos(az) + a * std::sin(az) * (glm::dot(a, glm::vec3(0.5f, 0, 0.75f)) < 0 ? -1.0f : 1.0f);
  const float elevation = glm::radians(22.0f);
  return view_framing(pts, glm::normalize(horizontal) * std::cos(elevation) + glm::vec3(0, std::sin(elevation), 0), aspect);
}

std::vector<Camera> panel_cameras(const PreparedSubjects& prepared, const std::vector<int>& subjects,
                                  const std::vector<glm::vec3>& offsets, PanelCamera mode, int first, int last,
                                  float aspect, double orbit_deg_per_s) {
  const int n = prepared.frames;
  if (mode == PanelCamera::Fixed)
    return std::vector<Camera>(static_cast<size_t>(n), framing_camera(prepared, subjects, offsets, first, last, aspect, 35.0f));
  std::vector<glm::vec3> targets;
  for (int f = 0; f < n; ++f) {
    glm::vec3 sum(0.0f);
    for (size_t k = 0; k < subjects.size(); ++k) {
      const SubjectMotion& s = prepared.subjects[size_t(subjects[k])];
      const Vec3& h = s.motion.at(subject_frame(s, f), kHips);
      sum += glm::vec3(float(h.x), 0.9f, float(h.z)) + offsets[k];
    }
    targets.push_back(sum / float(subjects.size()));
  }
  // A world panel with several subjects side by side steps back to fit them all.
  float spread = 0;
  for (const glm::vec3& o : offsets) spread = std::max(spread, glm::length(o - offsets[0]));
  const float distance = 3.4f + 0.9f * spread;
  // Offline, the camera may look ahead: a centred Gaussian (σ 0.4 s) smooths
  // the gait away without the lag a causal spring has at running speed.
  const int sigma = 24, radius = 3 * sigma;
  std::vector<glm::vec3> smooth(targets.size());
  for (int f = 0; f < n; ++f) {
    glm::vec3 sum(0.0f);
    float wsum = 0;
    for (int d = -radius; d <= radius; ++d) {
      float w = std::exp(-0.5f * float(d * d) / float(sigma * sigma));
      sum += w * targets[size_t(std::clamp(f + d, 0, n - 1))];
      wsum += w;
    }
    smooth[size_t(f)] = sum / wsum;
  }
  std::vector<Camera> cams = follow_cameras(smooth, 60.0, distance, 0.8f, 30.0f, 0.0f);
  if (mode == PanelCamera::Orbit) {
    for (int f = 0; f < n; ++f) {
      float az = glm::radians(30.0f + float(orbit_deg_per_s * (f - first) / 60.0));
      Camera& c = cams[size_t(f)];
      c.eye = c.target + glm::vec3(std::sin(az) * distance, 0.8f, std::cos(az) * distance);
    }
  }
  return cams;
}

}  // namespace strider
