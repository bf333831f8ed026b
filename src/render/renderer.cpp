#include "render/renderer.h"

#include <pmmintrin.h>
#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <xmmintrin.h>

#include <limits>
#include <mutex>

#include "render/sampling.h"

namespace strider {
namespace {

constexpr int kTile = 16;
constexpr float kEps = 1e-3f;

struct Tracer {
  const EmbreeScene& scene;
  std::vector<RayRecord>* record;
  uint64_t primary = 0, shadow = 0;

  bool intersect(const glm::vec3& o, const glm::vec3& d, RTCRayHit& rh) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    rh.ray.org_x = o.x; rh.ray.org_y = o.y; rh.ray.org_z = o.z;
    rh.ray.dir_x = d.x; rh.ray.dir_y = d.y; rh.ray.dir_z = d.z;
    rh.ray.tnear = 0; rh.ray.tfar = std::numeric_limits<float>::infinity();
    rh.ray.mask = 0xffffffffu; rh.ray.flags = 0; rh.ray.time = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene.handle(), &ctx, &rh);
    ++primary;
    if (record) record->push_back({o, d, std::numeric_limits<float>::infinity(), false});
    return rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
  }

  bool occluded(const glm::vec3& o, const glm::vec3& d, float tfar) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRay r;
    r.org_x = o.x; r.org_y = o.y; r.org_z = o.z;
    r.dir_x = d.x; r.dir_y = d.y; r.dir_z = d.z;
    r.tnear = 0; r.tfar = tfar; r.mask = 0xffffffffu; r.flags = 0; r.time = 0;
    rtcOccluded1(scene.handle(), &ctx, &r);
    ++shadow;
    if (record) record->push_back({o, d, tfar, true});
    return r.tfar < 0;
  }
};

glm::vec3 sky(const RenderSettings& s, const glm::vec3& d) {
  float t = std::clamp(d.y, 0.0f, 1.0f);
  return glm::mix(s.sky_horizon, s.sky_zenith, std::sqrt(t));
}

glm::vec3 shade_sample(Tracer& tr, const RenderSettings& s, const Ray& ray, Pcg32& rng, float cos_sun) {
  RTCRayHit rh;
  if (!tr.intersect(ray.origin, ray.direction, rh)) return sky(s, ray.direction);
  glm::vec3 p = ray.origin + rh.ray.tfar * ray.direction;
  glm::vec3 ng = glm::normalize(glm::vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
  if (glm::dot(ng, ray.direction) > 0) ng = -ng;
  // Smooth shading on meshes; rays leave along the geometric normal (no acne).
  glm::vec3 n = tr.scene.shading_normal(rh.hit.geomID, rh.hit.primID, rh.hit.u, rh.hit.v, ng);
  if (glm::dot(n, ng) < 0) n = -n;
  Colour albedo = tr.scene.albedo(rh.hit.geomID, rh.hit.primID, p);
  glm::vec3 origin = p + ng * kEps;
  glm::vec3 colour(0.0f);
  glm::vec3 l = sample_cone(s.sun_direction, cos_sun, rng.uniform(), rng.uniform());
  float ndl = glm::dot(n, l);
  if (ndl > 0 && !tr.occluded(origin, l, std::numeric_limits<float>::infinity()))
    colour += albedo * s.sun_colour * ndl;
  float open = 0;
  for (int i = 0; i < s.ao_rays; ++i) {
    glm::vec3 d = cosine_hemisphere(n, rng.uniform(), rng.uniform());
    if (!tr.occluded(origin, d, s.ao_distance)) open += 1;
  }
  glm::vec3 ambient = 0.5f * (s.sky_horizon + s.sky_zenith) * s.sky_light;
  colour += albedo * ambient * (s.ao_rays > 0 ? open / float(s.ao_rays) : 1.0f);
  return colour;
}

void centre_aovs(Tracer& tr, const CameraRays& rays, int x, int y, AovImage& a) {
  size_t i = size_t(y) * size_t(a.width) + size_t(x);
  Ray ray = rays.at(float(x) + 0.5f, float(y) + 0.5f);
  RTCRayHit rh;
  if (!tr.intersect(ray.origin, ray.direction, rh)) {
    a.depth[i] = AovImage::kSkyDepth;
    return;  // normal, albedo and id stay 0
  }
  glm::vec3 p = ray.origin + rh.ray.tfar * ray.direction;
  glm::vec3 ng = glm::normalize(glm::vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
  if (glm::dot(ng, ray.direction) > 0) ng = -ng;
  glm::vec3 n = tr.scene.shading_normal(rh.hit.geomID, rh.hit.primID, rh.hit.u, rh.hit.v, ng);
  if (glm::dot(n, ng) < 0) n = -n;
  Colour albedo = tr.scene.albedo(rh.hit.geomID, rh.hit.primID, p);
  a.depth[i] = glm::dot(p - rays.eye, glm::normalize(rays.forward));
  for (int c = 0; c < 3; ++c) {
    a.normal[3 * i + size_t(c)] = n[c];
    a.albedo[3 * i + size_t(c)] = albedo[c];
  }
  a.id[i] = tr.scene.object_id(rh.hit.geomID, rh.hit.primID);
}

}  // namespace

void set_flush_denormals() {
  _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
  _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

Image render_image(const EmbreeScene& scene, const Camera& camera, const RenderSettings& s,
                   uint32_t frame_seed, RenderStats* stats, std::vector<RayRecord>* record, AovImage* aovs) {
  Image image(s.width, s.height);
  if (aovs) {
    size_t n = size_t(s.width) * size_t(s.height);
    aovs->width = s.width;
    aovs->height = s.height;
    aovs->depth.assign(n, 0.0f);
    aovs->normal.assign(3 * n, 0.0f);
    aovs->albedo.assign(3 * n, 0.0f);
    aovs->id.assign(n, 0);
  }
  const int spp = std::max(s.spp, 1);
  const float cos_sun = std::cos(glm::radians(s.sun_angle_deg));
  std::atomic<uint64_t> primary{0}, shadow{0};
  std::mutex record_mutex;
  const CameraRays rays(camera, s.width, s.height);
  tbb::parallel_for(
      tbb::blocked_range2d<int>(0, s.height, kTile, 0, s.width, kTile),
      [&](const tbb::blocked_range2d<int>& r) {
        set_flush_denormals();
        std::vector<RayRecord> local_record;
        Tracer tr{scene, record ? &local_record : nullptr};
        std::vector<int> perm(size_t(spp), 0);
        for (int y = r.rows().begin(); y < r.rows().end(); ++y) {
          for (int x = r.cols().begin(); x < r.cols().end(); ++x) {
            Pcg32 rng(hash_u32(uint32_t(x) * 73856093u ^ uint32_t(y) * 19349663u ^ hash_u32(frame_seed)));
            // Latin hypercube: one sample per row and column stratum.
            for (int i = 0; i < spp; ++i) perm[i] = i;
            for (int i = spp - 1; i > 0; --i) std::swap(perm[i], perm[rng.next() % uint32_t(i + 1)]);
            glm::vec3 sum(0.0f);
            for (int i = 0; i < spp; ++i) {
              float px = float(x) + (float(i) + rng.uniform()) / float(spp);
              float py = float(y) + (float(perm[i]) + rng.uniform()) / float(spp);
              sum += shade_sample(tr, s, rays.at(px, py), rng, cos_sun);
            }
            float* out = image.at(x, y);
            out[0] = sum.x / float(spp);
            out[1] = sum.y / float(spp);
            out[2] = sum.z / float(spp);
            if (aovs) centre_aovs(tr, rays, x, y, *aovs);
          }
        }
        primary += tr.primary;
        shadow += tr.shadow;
        if (record) {
          std::lock_guard lock(record_mutex);
          record->insert(record->end(), local_record.begin(), local_record.end());
        }
      });
  if (stats) {
    stats->primary_rays += primary;
    stats->shadow_rays += shadow;
  }
  return image;
}

}  // namespace strider
