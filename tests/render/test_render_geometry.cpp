// The renderer against hand-computed values (issue 16): a sphere over the
// ground plane, every pixel's id and depth AOV against the pinhole camera's
// ray and the analytic ray–sphere and ray–plane intersections; the sphere's
// shadow where the sun puts it; the fixed and follow cameras against their
// definitions (camera.h); the sampling helpers' distributions (sampling.h).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "render/camera.h"
#include "render/embree_scene.h"
#include "render/renderer.h"
#include "render/sampling.h"
#include "render/scene.h"

using namespace strider;

namespace {

constexpr int kW = 96, kH = 64;
const glm::vec3 kCentre(0.5f, 1.2f, 0.0f);
constexpr float kRadius = 0.3f;

Camera test_camera() {
  Camera c;
  c.eye = glm::vec3(0.3f, 1.6f, -4.0f);
  c.target = glm::vec3(0.2f, 0.8f, 0.0f);
  c.vfov_deg = 40;
  return c;
}

// The textbook pinhole: forward f, right r = f × up, up u = r × f; pixel
// centre (x + ½, y + ½) maps to [−1, 1] across, with the aspect on x.
struct Pinhole {
  glm::dvec3 eye, f, r, u;
  double tan_half, aspect;
  explicit Pinhole(const Camera& c) {
    eye = glm::dvec3(c.eye);
    f = glm::normalize(glm::dvec3(c.target - c.eye));
    r = glm::normalize(glm::cross(f, glm::dvec3(c.up)));
    u = glm::cross(r, f);
    tan_half = std::tan(c.vfov_deg * 3.14159265358979 / 360);
    aspect = double(kW) / kH;
  }
  glm::dvec3 ray(int x, int y) const {
    double sx = (2 * (x + 0.5) / kW - 1) * tan_half * aspect, sy = (1 - 2 * (y + 0.5) / kH) * tan_half;
    return glm::normalize(f + sx * r + sy * u);
  }
  // World point → pixel coordinates (continuous; pixel centres at +0.5).
  glm::dvec2 project(const glm::dvec3& p) const {
    glm::dvec3 d = p - eye;
    double z = glm::dot(d, f);
    double sx = glm::dot(d, r) / z / (tan_half * aspect), sy = glm::dot(d, u) / z / tan_half;
    return {(sx + 1) / 2 * kW, (1 - sy) / 2 * kH};
  }
};

// Nearest t > 0 where the ray hits the sphere, or −1.
double hit_sphere(const glm::dvec3& o, const glm::dvec3& d, double* grazing = nullptr) {
  glm::dvec3 oc = o - glm::dvec3(kCentre);
  double b = glm::dot(oc, d), c = glm::dot(oc, oc) - double(kRadius) * kRadius, disc = b * b - c;
  if (grazing) *grazing = std::abs(std::sqrt(std::max(0.0, glm::dot(oc, oc) - b * b)) - kRadius);  // |ray-to-centre distance − r|
  if (disc < 0) return -1;
  double t = -b - std::sqrt(disc);
  return t > 0 ? t : -1;
}

struct Rendered {
  Image beauty;
  AovImage aovs;
};

Rendered render_sphere_scene(int spp) {
  SceneDesc desc;
  desc.spheres.push_back({kCentre, kRadius, Colour(0.8f, 0.3f, 0.2f), 1});
  EmbreeScene scene(desc);
  RenderSettings s;
  s.width = kW;
  s.height = kH;
  s.spp = spp;
  Rendered out;
  out.beauty = render_image(scene, test_camera(), s, 7, nullptr, nullptr, &out.aovs);
  return out;
}

}  // namespace

TEST(RenderGeometry, IdAndDepthOfEveryPixelMatchThePinholeAndTheAnalyticHits) {
  Rendered r = render_sphere_scene(1);
  const Pinhole cam(test_camera());
  int sphere_pixels = 0, ground_pixels = 0, sky_pixels = 0, grazing_skipped = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const size_t i = size_t(y) * kW + size_t(x);
      const glm::dvec3 d = cam.ray(x, y);
      double grazing = 0;
      const double ts = hit_sphere(cam.eye, d, &grazing);
      // The ground is the square |x|, |z| ≤ half_size on y = 0.
      double tp = d.y < 0 ? -cam.eye.y / d.y : -1;
      const glm::dvec3 on_ground = cam.eye + tp * d;
      const double half = Ground{}.half_size;
      if (tp > 0 && (std::abs(on_ground.x) > half || std::abs(on_ground.z) > half)) tp = -1;
      if (tp > 0 && std::abs(std::max(std::abs(on_ground.x), std::abs(on_ground.z)) - half) < 0.5) continue;  // its far edge
      if (grazing < 1e-3) {
        ++grazing_skipped;  // the silhouette's edge: float rounding decides
        continue;
      }
      const uint32_t id = r.aovs.id[i];
      const float depth = r.aovs.depth[i];
      if (ts > 0) {
        ++sphere_pixels;
        ASSERT_EQ(id, 1u) << "pixel " << x << "," << y << " should see the sphere";
        EXPECT_NEAR(depth, ts * glm::dot(d, cam.f), 1e-3) << x << "," << y;
        // The normal is the sphere's at the hit point.
        glm::dvec3 n = glm::normalize(cam.eye + ts * d - glm::dvec3(kCentre));
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(r.aovs.normal[3 * i + size_t(c)], n[c], 2e-3) << x << "," << y;
      } else if (tp > 0) {
        ++ground_pixels;
        ASSERT_EQ(id, 0u) << x << "," << y;
        EXPECT_NEAR(depth, tp * glm::dot(d, cam.f), 2e-3 * tp) << "ground at " << x << "," << y;
        EXPECT_NEAR(r.aovs.normal[3 * i + 1], 1.0f, 1e-5) << "the ground faces up";
      } else {
        ++sky_pixels;
        EXPECT_EQ(depth, AovImage::kSkyDepth) << x << "," << y;
      }
    }
  // The scene has all three, and few pixels sit on the silhouette's edge.
  EXPECT_GT(sphere_pixels, 100);
  EXPECT_GT(ground_pixels, 1000);
  EXPECT_GT(sky_pixels, 100);
  EXPECT_LT(grazing_skipped, 10);
  // Forward projection: the sphere's centre lands on a sphere pixel, and a
  // point 2 radii beside it (in the image's right direction) does not.
  glm::dvec2 c = cam.project(glm::dvec3(kCentre));
  EXPECT_EQ(r.aovs.id[size_t(c.y) * kW + size_t(c.x)], 1u) << c.x << "," << c.y;
  glm::dvec2 side = cam.project(glm::dvec3(kCentre) + 2.0 * kRadius * cam.r);
  ASSERT_LT(side.x, kW);
  EXPECT_EQ(r.aovs.id[size_t(side.y) * kW + size_t(side.x)], 0u);
  EXPECT_GT(side.x, c.x) << "the camera's right is the image's right";
}

TEST(RenderGeometry, TheShadowLiesWhereTheSunPutsIt) {
  Rendered r = render_sphere_scene(16);
  const Pinhole cam(test_camera());
  const glm::dvec3 sun = glm::normalize(glm::dvec3(RenderSettings{}.sun_direction));
  // The sphere's centre cast along the sun onto y = 0.
  const glm::dvec3 shadow = glm::dvec3(kCentre) - sun * (double(kCentre.y) / sun.y);
  // Shading on the ground: beauty over albedo (the checker's colour cancels).
  auto shading = [&](const glm::dvec3& p) {
    glm::dvec2 px = cam.project(p);
    const int x = int(px.x), y = int(px.y);
    EXPECT_TRUE(x >= 0 && x < kW && y >= 0 && y < kH) << "on screen: " << px.x << "," << px.y;
    const size_t i = size_t(y) * kW + size_t(x);
    EXPECT_EQ(r.aovs.id[i], 0u) << "the ground is visible there";
    double s = 0;
    for (int c = 0; c < 3; ++c) s += r.beauty.at(x, y)[c] / std::max(1e-3f, r.aovs.albedo[3 * i + size_t(c)]);
    return s / 3;
  };
  const glm::dvec3 across = glm::normalize(glm::cross(sun, glm::dvec3(0, 1, 0)));
  const double in_shadow = shading(shadow);
  // Lit ground: 1 m to either side of the shadow, and where the shadow would
  // be with the sun mirrored (toward the camera's side of the sphere).
  const glm::dvec3 mirrored = glm::dvec3(kCentre) + glm::dvec3(sun.x, -sun.y, sun.z) * (double(kCentre.y) / sun.y);
  for (const glm::dvec3& lit : {shadow + across, shadow - across, glm::dvec3(mirrored.x, 0, mirrored.z)})
    EXPECT_LT(in_shadow, 0.6 * shading(lit)) << "shadow " << in_shadow;
}

TEST(RenderGeometry, FrameBoxKeepsEveryCornerInView) {
  const glm::vec3 lo(-1.5f, 0, -3), hi(2.5f, 1.8f, 1);
  Camera c = frame_box(lo, hi, float(kW) / kH);
  const Pinhole cam(c);
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (int k = 0; k < 8; ++k) {
    glm::dvec3 p(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z);
    glm::dvec2 px = cam.project(p);
    EXPECT_GE(px.x, 0) << "corner " << k;
    EXPECT_LE(px.x, kW) << "corner " << k;
    EXPECT_GE(px.y, 0) << "corner " << k;
    EXPECT_LE(px.y, kH) << "corner " << k;
    min_x = std::min(min_x, px.x), max_x = std::max(max_x, px.x), min_y = std::min(min_y, px.y), max_y = std::max(max_y, px.y);
  }
  // It frames the box, not a speck of it.
  EXPECT_GT(std::max((max_x - min_x) / kW, (max_y - min_y) / kH), 0.5);
  // Seen from the front-left and above, looking at the centre.
  EXPECT_GT(c.eye.y, hi.y);
  EXPECT_NEAR(glm::length(c.target - 0.5f * (lo + hi)), 0, 1e-5);
}

TEST(RenderGeometry, FollowCameraIsACriticallyDampedSpringAtAFixedOffset) {
  // The hips stand, step 2 m along x at 1 s, then walk at 1.5 m/s from 4 s.
  const double fps = 60, smoothing = 0.5;
  std::vector<glm::vec3> hips;
  for (int t = 0; t < 600; ++t) {
    double s = t / fps;
    hips.push_back(glm::vec3(float(s < 1 ? 0 : s < 4 ? 2 : 2 + 1.5 * (s - 4)), 0.95f, 0.3f));
  }
  std::vector<Camera> cams = follow_cameras(hips, fps, 3.4f, 0.8f, 30, float(smoothing));
  ASSERT_EQ(cams.size(), hips.size());
  const float az = glm::radians(30.0f);
  const glm::vec3 offset(std::sin(az) * 3.4f, 0.8f, std::cos(az) * 3.4f);
  double previous = 0;
  for (int t = 0; t < 600; ++t) {
    const Camera& c = cams[size_t(t)];
    EXPECT_NEAR(glm::length(c.eye - c.target - offset), 0, 1e-5) << "fixed offset at frame " << t;
    EXPECT_NEAR(c.target.y, 0.85f, 1e-6);
    EXPECT_NEAR(c.target.z, 0.3f, 1e-5) << "the target's own z, unsmoothed when constant";
    if (t < 60) {
      EXPECT_NEAR(c.target.x, 0, 1e-6) << "at rest on the target";
    }
    if (t >= 60 && t < 240) {
      EXPECT_GE(c.target.x, previous - 1e-6) << "approaches without turning back, frame " << t;
      EXPECT_LE(c.target.x, 2 + 1e-4) << "no overshoot (critically damped), frame " << t;
    }
    previous = c.target.x;
  }
  EXPECT_NEAR(cams[239].target.x, 2, 0.01) << "settled within 3 s";
  // Following a steady walk, it lags by speed × smoothing time (2 v / ω).
  const double lag = hips[599].x - cams[599].target.x;
  EXPECT_NEAR(lag, 1.5 * smoothing, 0.03);
}

TEST(RenderGeometry, SamplingDistributionsHaveTheirMoments) {
  // Pcg32: uniform on [0, 1): mean ½, variance 1/12, every value below 1.
  Pcg32 rng(12345);
  double sum = 0, sq = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    float u = rng.uniform();
    ASSERT_GE(u, 0.0f);
    ASSERT_LT(u, 1.0f);
    sum += u, sq += double(u) * u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(sq / n - (sum / n) * (sum / n), 1.0 / 12, 0.002);
  // Seeds give different streams.
  Pcg32 a(1), b(2);
  int same = 0;
  for (int i = 0; i < 100; ++i) same += a.next() == b.next();
  EXPECT_LT(same, 3);
  // basis(n): orthonormal and right-handed for normals all over the sphere.
  for (int k = 0; k < 500; ++k) {
    glm::vec3 nrm = glm::normalize(glm::vec3(rng.uniform() - 0.5f, rng.uniform() - 0.5f, rng.uniform() - 0.5f));
    if (k == 0) nrm = glm::vec3(0, 0, -1);  // the branch at n.z < 0
    glm::vec3 t, bt;
    basis(nrm, t, bt);
    EXPECT_NEAR(glm::dot(t, nrm), 0, 1e-5);
    EXPECT_NEAR(glm::dot(bt, nrm), 0, 1e-5);
    EXPECT_NEAR(glm::dot(t, bt), 0, 1e-5);
    EXPECT_NEAR(glm::length(t), 1, 1e-5);
    EXPECT_NEAR(glm::dot(glm::cross(t, bt), nrm), 1, 1e-5);
  }
  // Cosine hemisphere: E[cos θ] = 2/3 and nothing below the surface.
  const glm::vec3 up = glm::normalize(glm::vec3(0.3f, 1, -0.2f));
  double cos_sum = 0;
  for (int i = 0; i < n; ++i) {
    float c = glm::dot(cosine_hemisphere(up, rng.uniform(), rng.uniform()), up);
    ASSERT_GE(c, -1e-6f);
    cos_sum += c;
  }
  EXPECT_NEAR(cos_sum / n, 2.0 / 3, 0.003);
  // Uniform cone: every direction inside, E[cos θ] = (1 + cos_max) / 2.
  const float cos_max = std::cos(glm::radians(10.0f));
  double cone_sum = 0;
  for (int i = 0; i < n; ++i) {
    float c = glm::dot(sample_cone(up, cos_max, rng.uniform(), rng.uniform()), up);
    ASSERT_GE(c, cos_max - 1e-5f);
    cone_sum += c;
  }
  EXPECT_NEAR(cone_sum / n, (1 + cos_max) / 2, 1e-4);
}
