// strider-bench: performance figures, printed (never asserted in tests).
//   strider-bench render [--size 640x360] [--spp 4] [--repeat 9] [--clip FILE]
// Renders the skeleton scene and, in the same run, traces exactly the same
// rays with a bare Embree loop (rtcIntersect1 / rtcOccluded1 over TBB), so the
// ratio shows what shading, sampling and bookkeeping cost on top of Embree.
#include <CLI/CLI.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>

#include "core/error.h"
#include "motion/load.h"
#include "render/embree_scene.h"
#include "render/renderer.h"
#include "shot/skeleton_scene.h"

using namespace strider;
using Clock = std::chrono::steady_clock;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// A standing figure walking in place, for when no clip is given.
JointMotion default_motion() {
  JointMotion m;
  m.name = "synthetic";
  m.fps = 60;
  const Vec3 pose[kJoints] = {{0, .95, 0}, {.09, .9, 0}, {.09, .5, .02}, {.09, .08, 0}, {.09, .02, .13},
                              {-.09, .9, 0}, {-.09, .5, .02}, {-.09, .08, 0}, {-.09, .02, .13}, {0, 1.05, -.01},
                              {0, 1.25, 0}, {0, 1.5, 0}, {0, 1.6, .02}, {.18, 1.42, 0}, {.22, 1.15, 0},
                              {.24, .9, .03}, {.25, .8, .04}, {-.18, 1.42, 0}, {-.22, 1.15, 0}, {-.24, .9, .03},
                              {-.25, .8, .04}};
  for (int f = 0; f < 120; ++f)
    for (int j = 0; j < kJoints; ++j) m.positions.push_back(pose[j] + Vec3(0, 0, f * 0.02));
  return m;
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
        RTCRay ray{rr.origin.x, rr.origin.y, rr.origin.z, 0, rr.direction.x, rr.direction.y, rr.direction.z, 0,
                   rr.tfar, 0xffffffffu, 0, 0};
        rtcOccluded1(scene.handle(), &ctx, &ray);
      } else {
        RTCRayHit rh;
        rh.ray = RTCRay{rr.origin.x, rr.origin.y, rr.origin.z, 0, rr.direction.x, rr.direction.y, rr.direction.z, 0,
                        rr.tfar, 0xffffffffu, 0, 0};
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene.handle(), &ctx, &rh);
      }
    }
  });
  return std::chrono::duration<double>(Clock::now() - start).count();
}

int bench_render(int width, int height, int spp, int repeat, const std::string& clip) {
  JointMotion m = clip.empty() ? default_motion() : load_motion(clip);
  int frame = m.frames() / 2;
  auto contacts = std::array<uint8_t, 4>{1, 1, 0, 0};
  RenderSettings s;
  s.width = width;
  s.height = height;
  s.spp = spp;
  std::vector<glm::vec3> targets;
  for (int f = 0; f < m.frames(); ++f) targets.emplace_back(float(m.at(f, kHips).x), 0.9f, float(m.at(f, kHips).z));
  Camera cam = follow_cameras(targets, m.fps)[size_t(frame)];

  std::vector<double> build_s, render_s, raw_s;
  RenderStats stats;
  std::vector<RayRecord> rays;
  for (int i = 0; i < repeat; ++i) {
    auto t0 = Clock::now();
    SceneDesc desc;
    desc.curves.push_back({ground_path(m), 0.012f, SkeletonStyle{}.path});
    add_skeleton(desc, m, frame, contacts);
    EmbreeScene scene(desc);
    auto t1 = Clock::now();
    RenderStats st;
    render_image(scene, cam, s, uint32_t(frame), &st);
    auto t2 = Clock::now();
    build_s.push_back(std::chrono::duration<double>(t1 - t0).count());
    render_s.push_back(std::chrono::duration<double>(t2 - t1).count());
    if (i == 0) {
      stats = st;
      render_image(scene, cam, s, uint32_t(frame), nullptr, &rays);
    }
    raw_s.push_back(raw_trace(scene, rays));
  }
  double render = median(render_s), raw = median(raw_s), build = median(build_s);
  double total_rays = double(stats.total());
  std::printf("render benchmark: skeleton scene %dx%d, %d spp, %d runs (median), Embree ISA %s, %s\n", width, height,
              spp, repeat, embree_isa().c_str(), clip.empty() ? "synthetic pose" : clip.c_str());
  std::printf("  rays per frame        %.0f (%.0f primary, %.0f shadow+AO)\n", total_rays, double(stats.primary_rays),
              double(stats.shadow_rays));
  std::printf("  scene build           %8.3f ms\n", build * 1e3);
  std::printf("  renderer frame        %8.2f ms   %7.2f Mrays/s\n", render * 1e3, total_rays / render * 1e-6);
  std::printf("  raw Embree same rays  %8.2f ms   %7.2f Mrays/s\n", raw * 1e3, total_rays / raw * 1e-6);
  std::printf("  renderer / raw rays/s %8.2f\n", raw / render);
  std::printf("  frames per second     %8.2f (build + render)\n", 1.0 / (render + build));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"strider-bench: performance figures (printed, not asserted)"};
  app.require_subcommand(1);
  std::string size = "640x360", clip;
  int spp = 4, repeat = 9;
  auto* render = app.add_subcommand("render", "skeleton scene: renderer vs a raw Embree loop over the same rays");
  render->add_option("--size", size, "WIDTHxHEIGHT")->default_val("640x360");
  render->add_option("--spp", spp, "samples per pixel")->default_val(4);
  render->add_option("--repeat", repeat, "runs; the median is reported")->default_val(9);
  render->add_option("--clip", clip, "motion file to pose the skeleton from (default: a synthetic pose)");
  CLI11_PARSE(app, argc, argv);
  try {
    int w = 0, h = 0;
    if (std::sscanf(size.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16) fail({"", 0, "--size"}, "expected WIDTHxHEIGHT");
    if (*render) return bench_render(w, h, std::max(spp, 1), std::max(repeat, 1), clip);
  } catch (const InputError& e) {
    std::fprintf(stderr, "strider-bench: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
