#include "render/renderer.h"

#include <pmmintrin.h>
#include <xmmintrin.h>

#include <limits>
#include <mutex>

#include "core/parallel.h"
#include "render/sampling.h"

namespace strider {
namespace {

constexpr int kTile = 16;
constexpr float kEps = 1e-3f;
constexpr float kInf = std::numeric_limits<float>::infinity();

RTCRay make_ray(const glm::vec3& o, const glm::vec3& d, float tfar) {
  RTCRay r;
  r.org_x = o.x, r.org_y = o.y, r.org_z = o.z, r.tnear = 0;
  r.dir_x = d.x, r.dir_y = d.y, r.dir_z = d.z, r.time = 0;
  r.tfar = tfar, r.mask = 0xffffffffu, r.id = 0, r.flags = 0;
  return r;
}

glm::vec3 sky(const RenderSettings& s, const glm::vec3& d) {
  float t = std::clamp(d.y, 0.0f, 1.0f);
  return glm::mix(s.sky_horizon, s.sky_zenith, std::sqrt(t));
}

// A surface point a camera ray found, ready to shade.
struct Hit {
  glm::vec3 origin;  // offset along the geometric normal (no self-shadowing)
  glm::vec3 normal;  // shading normal, facing the ray
  Colour albedo;
};

Hit surface_hit(const EmbreeScene& scene, const RTCRayHit& rh) {
  glm::vec3 dir(rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z);
  glm::vec3 p = glm::vec3(rh.ray.org_x, rh.ray.org_y, rh.ray.org_z) + rh.ray.tfar * dir;
  glm::vec3 ng = glm::normalize(glm::vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
  if (glm::dot(ng, dir) > 0) ng = -ng;
  // Smooth shading on meshes; rays leave along the geometric normal (no acne).
  glm::vec3 n = scene.shading_normal(rh.hit.geomID, rh.hit.primID, rh.hit.u, rh.hit.v, ng);
  if (glm::dot(n, ng) < 0) n = -n;
  return {p + ng * kEps, n, scene.albedo(rh.hit.geomID, rh.hit.primID, p)};
}

RTCRayHit camera_ray(const Ray& r) {
  RTCRayHit rh;
  rh.ray = make_ray(r.origin, r.direction, kInf);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

void centre_aovs(const EmbreeScene& scene, const CameraRays& rays, int x, int y, AovImage& a, uint64_t& primary) {
  size_t i = size_t(y) * size_t(a.width) + size_t(x);
  RTCRayHit rh = camera_ray(rays.at(float(x) + 0.5f, float(y) + 0.5f));
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  rtcIntersect1(scene.handle(), &ctx, &rh);
  ++primary;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
    a.depth[i] = AovImage::kSkyDepth;
    return;  // normal, albedo and id stay 0
  }
  Hit h = surface_hit(scene, rh);
  glm::vec3 p = h.origin;
  a.depth[i] = glm::dot(p - rays.eye, glm::normalize(rays.forward));
  for (int c = 0; c < 3; ++c) {
    a.normal[3 * i + size_t(c)] = h.normal[c];
    a.albedo[3 * i + size_t(c)] = h.albedo[c];
  }
  a.id[i] = scene.object_id(rh.hit.geomID, rh.hit.primID);
}

// Shading samples (sun and AO directions): the R2 low-discrepancy sequence
// (Roberts 2018) shifted per pixel by interleaved gradient noise (Jimenez
// 2014). Neighbouring pixels get well-spread samples, so at 1-2 spp the sun
// and AO noise is a fine, even grain instead of white-noise speckle; the
// frame seed turns the pattern from frame to frame.
inline float fract(float v) { return v - std::floor(v); }

// A pixel's shift of the sequence, for one frame.
glm::vec2 pixel_shift(int x, int y, uint32_t frame_seed) {
  auto ign = [](float fx, float fy) { return fract(52.9829189f * fract(0.06711056f * fx + 0.00583715f * fy)); };
  const float turn = float(hash_u32(frame_seed) & 0xffff) / 65536.0f;
  return {fract(ign(float(x), float(y)) + turn), ign(float(x) + 47.0f, float(y) + 17.0f)};
}

// Element `n` of the pixel's shifted sequence.
glm::vec2 shading_sample(const glm::vec2& shift, int n) {
  return {fract(shift.x + 0.7548776662f * float(n)), fract(shift.y + 0.5698402910f * float(n))};
}

// One tile, traced as a wavefront: for each sample index, every pixel's
// camera ray goes to Embree in one coherent stream, then every sun ray,
// then every AO ray. Each pixel keeps its own random stream and draws in
// the same order a one-ray-at-a-time loop would (jitter, sun, AO).
struct TileTracer {
  const EmbreeScene& scene;
  const RenderSettings& s;
  const CameraRays& rays;
  float cos_sun;
  std::vector<RayRecord>* record;
  uint64_t primary = 0, shadow = 0;

  std::vector<Pcg32> rng;
  std::vector<glm::vec2> shift;
  std::vector<int> perm;
  std::vector<glm::vec3> sum;
  std::vector<RTCRayHit> cam;
  std::vector<RTCRay> sun, ao;
  std::vector<Hit> hits;
  std::vector<float> ndl;
  std::vector<uint8_t> hit, lit;

  void trace(int x0, int x1, int y0, int y1, uint32_t frame_seed, Image& image) {
    const int w = x1 - x0, n = w * (y1 - y0), spp = std::max(s.spp, 1), nao = std::max(s.ao_rays, 0);
    rng.clear();
    shift.clear();
    perm.assign(size_t(n) * size_t(spp), 0);
    sum.assign(size_t(n), glm::vec3(0.0f));
    cam.resize(size_t(n)), sun.resize(size_t(n)), ao.resize(size_t(n) * size_t(nao));
    hits.resize(size_t(n)), ndl.resize(size_t(n)), hit.resize(size_t(n)), lit.resize(size_t(n));
    for (int p = 0; p < n; ++p) {
      const int x = x0 + p % w, y = y0 + p / w;
      rng.emplace_back(hash_u32(uint32_t(x) * 73856093u ^ uint32_t(y) * 19349663u ^ hash_u32(frame_seed)));
      shift.push_back(pixel_shift(x, y, frame_seed));
      // Latin hypercube: one sample per row and column stratum.
      int* pp = &perm[size_t(p) * size_t(spp)];
      for (int i = 0; i < spp; ++i) pp[i] = i;
      for (int i = spp - 1; i > 0; --i) std::swap(pp[i], pp[rng[size_t(p)].next() % uint32_t(i + 1)]);
    }
    RTCIntersectContext coherent, incoherent;
    rtcInitIntersectContext(&coherent);
    coherent.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcInitIntersectContext(&incoherent);
    const glm::vec3 ambient = 0.5f * (s.sky_horizon + s.sky_zenith) * s.sky_light;
    for (int i = 0; i < spp; ++i) {
      for (int p = 0; p < n; ++p) {
        Pcg32& r = rng[size_t(p)];
        float px = float(x0 + p % w) + (float(i) + r.uniform()) / float(spp);
        float py = float(y0 + p / w) + (float(perm[size_t(p) * size_t(spp) + size_t(i)]) + r.uniform()) / float(spp);
        cam[size_t(p)] = camera_ray(rays.at(px, py));
      }
      rtcIntersect1M(scene.handle(), &coherent, cam.data(), unsigned(n), sizeof(RTCRayHit));
      primary += uint64_t(n);
      int shadows = 0;
      for (int p = 0; p < n; ++p) {
        const RTCRayHit& rh = cam[size_t(p)];
        if (record) record->push_back({{rh.ray.org_x, rh.ray.org_y, rh.ray.org_z}, {rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z}, kInf, false});
        hit[size_t(p)] = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
        if (!hit[size_t(p)]) {
          sum[size_t(p)] += sky(s, glm::vec3(rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z));
          for (int k = 0; k < nao; ++k) ao[size_t(p * nao + k)] = make_ray(glm::vec3(0.0f), glm::vec3(0, 1, 0), -kInf);
          sun[size_t(p)] = make_ray(glm::vec3(0.0f), glm::vec3(0, 1, 0), -kInf);
          continue;
        }
        const Hit& h = hits[size_t(p)] = surface_hit(scene, rh);
        const int first = int(frame_seed % 64u) * spp * (1 + nao) + i * (1 + nao);  // this sample's elements
        Pcg32& r = rng[size_t(p)];
        auto next2 = [&](int n) {
          if (s.low_discrepancy) return shading_sample(shift[size_t(p)], n);
          float u = r.uniform();
          return glm::vec2(u, r.uniform());
        };
        glm::vec2 su = next2(first);
        glm::vec3 l = sample_cone(s.sun_direction, cos_sun, su.x, su.y);
        ndl[size_t(p)] = glm::dot(h.normal, l);
        lit[size_t(p)] = ndl[size_t(p)] > 0;
        // Inactive rays (tnear > tfar) are skipped by Embree.
        sun[size_t(p)] = make_ray(h.origin, l, lit[size_t(p)] ? kInf : -kInf);
        shadows += lit[size_t(p)];
        for (int k = 0; k < nao; ++k) {
          glm::vec2 au = next2(first + 1 + k);
          ao[size_t(p * nao + k)] = make_ray(h.origin, cosine_hemisphere(h.normal, au.x, au.y), s.ao_distance);
        }
      }
      rtcOccluded1M(scene.handle(), &coherent, sun.data(), unsigned(n), sizeof(RTCRay));
      if (nao > 0) rtcOccluded1M(scene.handle(), &incoherent, ao.data(), unsigned(n * nao), sizeof(RTCRay));
      shadow += uint64_t(shadows);
      for (int p = 0; p < n; ++p) {
        if (!hit[size_t(p)]) continue;
        const Hit& h = hits[size_t(p)];
        glm::vec3 colour(0.0f);
        // An occluded ray comes back with tfar = -inf.
        if (lit[size_t(p)] && sun[size_t(p)].tfar >= 0) colour += h.albedo * s.sun_colour * ndl[size_t(p)];
        float open = 0;
        for (int k = 0; k < nao; ++k) open += ao[size_t(p * nao + k)].tfar >= 0 ? 1.0f : 0.0f;
        colour += h.albedo * ambient * (nao > 0 ? open / float(nao) : 1.0f);
        sum[size_t(p)] += colour;
        shadow += uint64_t(nao);
        if (record) {
          const RTCRay& sr = sun[size_t(p)];
          if (lit[size_t(p)]) record->push_back({h.origin, {sr.dir_x, sr.dir_y, sr.dir_z}, kInf, true});
          for (int k = 0; k < nao; ++k) {
            const RTCRay& a = ao[size_t(p * nao + k)];
            record->push_back({h.origin, {a.dir_x, a.dir_y, a.dir_z}, s.ao_distance, true});
          }
        }
      }
    }
    for (int p = 0; p < n; ++p) {
      float* out = image.at(x0 + p % w, y0 + p / w);
      for (int c = 0; c < 3; ++c) out[c] = sum[size_t(p)][c] / float(spp);
    }
  }
};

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
  const float cos_sun = std::cos(glm::radians(s.sun_angle_deg));
  std::atomic<uint64_t> primary{0}, shadow{0};
  const CameraRays rays(camera, s.width, s.height);
  // 16×16 tiles on the process's pool; each tile's ray records are kept
  // apart and joined in tile order, so the record is the same whatever the
  // thread count.
  const int tiles_x = (s.width + kTile - 1) / kTile, tiles_y = (s.height + kTile - 1) / kTile;
  std::vector<std::vector<RayRecord>> tile_records(record ? size_t(tiles_x) * size_t(tiles_y) : 0);
  parallel_for(long(tiles_x) * tiles_y, 1, [&](long begin, long end) {
    set_flush_denormals();
    for (long k = begin; k < end; ++k) {
      const int x0 = int(k % tiles_x) * kTile, y0 = int(k / tiles_x) * kTile;
      const int x1 = std::min(x0 + kTile, s.width), y1 = std::min(y0 + kTile, s.height);
      TileTracer tr{scene, s, rays, cos_sun, record ? &tile_records[size_t(k)] : nullptr};
      tr.trace(x0, x1, y0, y1, frame_seed, image);
      if (aovs)
        for (int y = y0; y < y1; ++y)
          for (int x = x0; x < x1; ++x) centre_aovs(scene, rays, x, y, *aovs, tr.primary);
      primary += tr.primary;
      shadow += tr.shadow;
    }
  });
  if (record)
    for (const auto& r : tile_records) record->insert(record->end(), r.begin(), r.end());
  if (stats) {
    stats->primary_rays += primary;
    stats->shadow_rays += shadow;
  }
  return image;
}

}  // namespace strider
