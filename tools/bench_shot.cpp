#include "tools/bench_shot.h"

#include <tbb/parallel_for.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "core/files.h"
#include "render/embree_scene.h"
#include "render/renderer.h"
#include "shot/body_scene.h"
#include "shot/shot_cameras.h"
#include "shot/shot_render.h"
#include "shot/shot_scene.h"
#include "synth/model_registry.h"

namespace strider::bench {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct FrameTimes {
  double skin = 0, scene = 0, trace = 0, raw = 0, raw_streams = 0, describe = 0;
  uint64_t rays = 0;
};

// Renders `frames` frames of subject 0 at the given settings; per-frame means.
FrameTimes time_frames(const PreparedSubjects& prepared, const ShotGeometry& geometry, const std::vector<int>& frames,
                       const RenderSettings& settings, bool compare_raw) {
  const std::vector<int> subjects = {0};
  const std::vector<glm::vec3> offsets = {glm::vec3(0.0f)};
  std::vector<Camera> cams = panel_cameras(prepared, subjects, offsets, PanelCamera::Follow, frames.front(), frames.back(),
                                           float(settings.width) / float(settings.height), 0);
  FrameTimes t;
  std::unique_ptr<EmbreeScene> persistent;
  for (int f : frames) {
    auto t0 = Clock::now();
    double skin = 0;
    SceneDesc desc = panel_scene(prepared, geometry, subjects, offsets, f, &skin);
    auto tu = Clock::now();
    t.describe += std::chrono::duration<double>(tu - t0).count() - skin;
    if (persistent)
      persistent->update(std::move(desc));  // refit, as shots do
    else
      persistent = std::make_unique<EmbreeScene>(desc);
    const EmbreeScene& scene = *persistent;
    t.skin += skin;
    t.scene += since(t0) - skin;
    auto t1 = Clock::now();
    RenderStats stats;
    render_image(scene, cams[size_t(f)], settings, uint32_t(f), &stats);
    t.trace += since(t1);
    t.rays += stats.total();
    if (compare_raw) {
      std::vector<RayRecord> rays;
      render_image(scene, cams[size_t(f)], settings, uint32_t(f), nullptr, &rays);
      t.raw += raw_trace(scene, rays);
      t.raw_streams += raw_trace_streams(scene, rays);
    }
  }
  const double n = double(frames.size());
  t.skin /= n, t.scene /= n, t.describe /= n, t.trace /= n, t.raw /= n, t.raw_streams /= n;
  t.rays /= uint64_t(frames.size());
  return t;
}

}  // namespace

double raw_trace_streams(const EmbreeScene& scene, const std::vector<RayRecord>& rays) {
  // Like the renderer: camera and sun rays as coherent streams of a tile's
  // size, AO rays as incoherent ones; the rays in recorded order.
  auto start = Clock::now();
  const size_t chunk = 256;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, (rays.size() + chunk - 1) / chunk, 4), [&](const tbb::blocked_range<size_t>& r) {
    set_flush_denormals();
    RTCIntersectContext coherent, incoherent;
    rtcInitIntersectContext(&coherent);
    coherent.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcInitIntersectContext(&incoherent);
    std::vector<RTCRayHit> hits;
    std::vector<RTCRay> sun, ao;
    for (size_t c = r.begin(); c < r.end(); ++c) {
      hits.clear(), sun.clear(), ao.clear();
      for (size_t i = c * chunk; i < std::min(rays.size(), (c + 1) * chunk); ++i) {
        const RayRecord& rr = rays[i];
        RTCRay ray{rr.origin.x, rr.origin.y, rr.origin.z, 0, rr.direction.x, rr.direction.y, rr.direction.z, 0, rr.tfar, 0xffffffffu, 0, 0};
        if (!rr.shadow) {
          RTCRayHit rh;
          rh.ray = ray;
          rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
          rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
          hits.push_back(rh);
        } else if (std::isinf(rr.tfar)) {
          sun.push_back(ray);
        } else {
          ao.push_back(ray);
        }
      }
      if (!hits.empty()) rtcIntersect1M(scene.handle(), &coherent, hits.data(), unsigned(hits.size()), sizeof(RTCRayHit));
      if (!sun.empty()) rtcOccluded1M(scene.handle(), &coherent, sun.data(), unsigned(sun.size()), sizeof(RTCRay));
      if (!ao.empty()) rtcOccluded1M(scene.handle(), &incoherent, ao.data(), unsigned(ao.size()), sizeof(RTCRay));
    }
  });
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double raw_trace(const EmbreeScene& scene, const std::vector<RayRecord>& rays) {
  auto start = Clock::now();
  tbb::parallel_for(tbb::blocked_range<size_t>(0, rays.size(), 4096), [&](const tbb::blocked_range<size_t>& r) {
    set_flush_denormals();
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    for (size_t i = r.begin(); i < r.end(); ++i) {
      const RayRecord& rr = rays[i];
      if (rr.shadow) {
        RTCRay ray{rr.origin.x, rr.origin.y, rr.origin.z, 0, rr.direction.x, rr.direction.y, rr.direction.z, 0, rr.tfar, 0xffffffffu, 0, 0};
        rtcOccluded1(scene.handle(), &ctx, &ray);
      } else {
        RTCRayHit rh;
        rh.ray =
            RTCRay{rr.origin.x, rr.origin.y, rr.origin.z, 0, rr.direction.x, rr.direction.y, rr.direction.z, 0, rr.tfar, 0xffffffffu, 0, 0};
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene.handle(), &ctx, &rh);
      }
    }
  });
  return std::chrono::duration<double>(Clock::now() - start).count();
}

int bench_shot(const std::string& shot_file, int n, bool demo) {
  ShotSpec shot = read_shot(shot_file);
  auto synthesized =
      std::find_if(shot.subjects.begin(), shot.subjects.end(), [](const SubjectSpec& s) { return find_model_kind(s.kind) != nullptr; });
  if (synthesized == shot.subjects.end()) synthesized = shot.subjects.begin();
  SubjectSpec subject = *synthesized;
  subject.show = ShowMode::Mesh;
  shot.subjects = {subject};
  PreparedSubjects prepared = prepare_subjects(shot, default_shot_paths());
  ShotGeometry geometry = shot_geometry(shot, prepared);
  std::vector<int> frames;
  for (int i = 0; i < n; ++i) frames.push_back(std::min(prepared.frames - 1, 60 + 2 * i));  // 30 fps from t = 1 s

  RenderSettings preview;
  QualitySettings pq = quality_preset("preview"), fq = quality_preset("final");
  preview.width = pq.width, preview.height = pq.height, preview.spp = pq.spp, preview.ao_rays = pq.ao_rays;
  RenderSettings final_settings = preview;
  final_settings.width = fq.width, final_settings.height = fq.height, final_settings.spp = fq.spp, final_settings.ao_rays = fq.ao_rays;

  FrameTimes p = time_frames(prepared, geometry, frames, preview, true);
  RenderSettings white = preview;
  white.low_discrepancy = false;
  FrameTimes wn = time_frames(prepared, geometry, frames, white, false);
  std::vector<int> few(frames.begin(), frames.begin() + std::min<size_t>(3, frames.size()));
  FrameTimes f = time_frames(prepared, geometry, few, final_settings, false);
  const double frame = p.skin + p.scene + p.trace;
  std::printf("shot benchmark: %s, %s subject (%s, %d vertices), Embree ISA %s; means over %d preview and %zu final frames\n",
              shot_file.c_str(), subject.kind.c_str(), subject.body.filename().string().c_str(),
              int(prepared.subjects[0].body->v_template.rows()), embree_isa().c_str(), n, few.size());
  std::printf("  preview %dx%d, %d spp, %d AO\n", preview.width, preview.height, preview.spp, preview.ao_rays);
  std::printf("    skinning + normals     %8.2f ms\n", p.skin * 1e3);
  std::printf("    scene update           %8.2f ms   (geometry %.2f ms, Embree refit and curves %.2f ms)\n", p.scene * 1e3,
              p.describe * 1e3, (p.scene - p.describe) * 1e3);
  std::printf("    ray tracing            %8.2f ms   %6.2f Mrays/s (%llu rays)\n", p.trace * 1e3, p.rays / p.trace * 1e-6,
              (unsigned long long)p.rays);
  std::printf("    raw Embree, one by one %8.2f ms   %6.2f Mrays/s (rtcIntersect1/rtcOccluded1)\n", p.raw * 1e3, p.rays / p.raw * 1e-6);
  std::printf("    raw Embree, streams    %8.2f ms   %6.2f Mrays/s (rtcIntersect1M/rtcOccluded1M, 256 rays)\n", p.raw_streams * 1e3,
              p.rays / p.raw_streams * 1e-6);
  std::printf("    renderer / raw rays/s  %8.2f      (vs streams; target >= 0.70)\n", p.raw_streams / p.trace);
  std::printf("    renderer / one by one  %8.2f\n", p.raw / p.trace);
  std::printf("    skin + scene share     %8.1f %%    (target <= 5 %%)\n", 100 * (p.skin + p.scene) / frame);
  std::printf("    frames per second      %8.1f      (target >= 20)\n", 1 / frame);
  std::printf("    white-noise sampling   %8.2f ms tracing: low-discrepancy / white noise %.2f\n", wn.trace * 1e3, p.trace / wn.trace);
  std::printf("  final %dx%d, %d spp, %d AO\n", final_settings.width, final_settings.height, final_settings.spp, final_settings.ao_rays);
  std::printf("    seconds per frame      %8.2f      (target <= 2)\n", f.skin + f.scene + f.trace);
  if (demo) {
    std::filesystem::path dir = std::filesystem::temp_directory_path() / ("strider-bench-demo-" + std::to_string(::getpid()));
    RenderShotOptions o;
    o.out_root = dir;
    auto t0 = Clock::now();
    ShotResult r = render_shot(read_shot("scenes/demo.toml"), o);
    double total = since(t0);
    std::filesystem::remove_all(dir);
    std::printf("  demo shot scenes/demo.toml: %d frames x %d panels, video: %.1f s end to end (target <= 180 s)\n", r.frames, r.panels,
                total);
    std::printf("    prepare %.1f, skin %.1f, scene %.1f, trace %.1f, write %.1f, stills %.1f, video %.1f s\n", r.timings.prepare,
                r.timings.skin, r.timings.scene, r.timings.trace, r.timings.write, r.timings.stills, r.timings.video);
  }
  return 0;
}

}  // namespace strider::bench
