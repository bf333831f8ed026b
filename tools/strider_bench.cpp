// strider-bench: performance figures, printed (never asserted in tests).
//   strider-bench render [--size 640x360] [--spp 4] [--repeat 9] [--clip FILE]
//   strider-bench contacts [--data ../shared/mocap/cmu/asfamc]
//   strider-bench nn [--batch 32] [--no-torch]   network speed (and PyTorch's)
//   strider-bench footsteps [--data ../shared/mocap/cmu]  square-wave contact agreement
//   strider-bench synth [--script scenes/demo.toml] [--models models] [--no-nn]  control → motion ms
//   strider-bench body [--body smpl/strider_neutral.npz]  skinning/fit ms, fit error, skating
//   strider-bench shot [--frames 30] [--demo]  body frames vs the render targets; the demo end to end
//   strider-bench threads [--repeat 5] [--only S] each stage with 1 and 2 threads, quiet and beside busy processes
//   strider-bench nn-dump DIR                   tensors for tools/torch_check.py
// Renders the skeleton scene and, in the same run, traces exactly the same
// rays with bare Embree loops (one by one, and through the stream API the
// renderer uses), so the ratio shows what shading, sampling and bookkeeping
// cost on top of Embree.
#include <tbb/parallel_for.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>

#include "core/error.h"
#include "core/parallel.h"
#include "core/text.h"
#include "motion/contacts.h"
#include "motion/load.h"
#include "render/embree_scene.h"
#include "render/renderer.h"
#include "shot/skeleton_scene.h"
#include "tools/bench_body.h"
#include "tools/bench_footsteps.h"
#include "tools/bench_nn.h"
#include "tools/bench_shot.h"
#include "tools/bench_synth.h"
#include "tools/bench_stats.h"
#include "tools/bench_threads.h"
#include "tools/cli_flags.h"

using namespace strider;
using Clock = std::chrono::steady_clock;

namespace {

using strider::bench::median;

// A standing figure walking in place, for when no clip is given.
JointMotion default_motion() {
  JointMotion m;
  m.name = "synthetic";
  m.fps = 60;
  const Vec3 pose[kJoints] = {{0, .95, 0},     {.09, .9, 0},    {.09, .5, .02},   {.09, .08, 0},   {.09, .02, .13}, {-.09, .9, 0},
                              {-.09, .5, .02}, {-.09, .08, 0},  {-.09, .02, .13}, {0, 1.05, -.01}, {0, 1.25, 0},    {0, 1.5, 0},
                              {0, 1.6, .02},   {.18, 1.42, 0},  {.22, 1.15, 0},   {.24, .9, .03},  {.25, .8, .04},  {-.18, 1.42, 0},
                              {-.22, 1.15, 0}, {-.24, .9, .03}, {-.25, .8, .04}};
  for (int f = 0; f < 120; ++f)
    for (int j = 0; j < kJoints; ++j) m.positions.push_back(pose[j] + Vec3(0, 0, f * 0.02));
  return m;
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

  std::vector<double> build_s, render_s, raw_s, stream_s;
  RenderStats stats;
  std::vector<RayRecord> rays;
  for (int i = 0; i < repeat; ++i) {
    auto t0 = Clock::now();
    EmbreeScene scene(skeleton_frame_scene(m, frame, contacts, ground_path(m)));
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
    raw_s.push_back(bench::raw_trace(scene, rays));
    stream_s.push_back(bench::raw_trace_streams(scene, rays));
  }
  double render = median(render_s), raw = median(raw_s), build = median(build_s), streams = median(stream_s);
  double total_rays = double(stats.total());
  std::printf("render benchmark: skeleton scene %dx%d, %d spp, %d runs (median), Embree ISA %s, %s\n", width, height, spp, repeat,
              embree_isa().c_str(), clip.empty() ? "synthetic pose" : clip.c_str());
  std::printf("  rays per frame        %.0f (%.0f primary, %.0f shadow+AO)\n", total_rays, double(stats.primary_rays),
              double(stats.shadow_rays));
  std::printf("  scene build           %8.3f ms\n", build * 1e3);
  std::printf("  renderer frame        %8.2f ms   %7.2f Mrays/s\n", render * 1e3, total_rays / render * 1e-6);
  std::printf("  raw Embree, one by one %7.2f ms   %7.2f Mrays/s (rtcIntersect1/rtcOccluded1)\n", raw * 1e3, total_rays / raw * 1e-6);
  std::printf("  raw Embree, streams   %8.2f ms   %7.2f Mrays/s (rtcIntersect1M/rtcOccluded1M, as the renderer)\n", streams * 1e3,
              total_rays / streams * 1e-6);
  std::printf("  renderer / raw rays/s %8.2f (vs streams; %.2f vs one by one)\n", streams / render, raw / render);
  std::printf("  frames per second     %8.2f (build + render)\n", 1.0 / (render + build));
  return 0;
}

// Agreement of strider's contact detector with the detector of Holden's
// later learned-motion-matching pipeline (speed < 0.15 m/s by central
// differences, no height gate, the same 5-frame majority filter), over every
// AMC in a folder, plus the stance share each finds.
int bench_contacts(const std::string& dir) {
  ContactParams ours, lmm;
  lmm.heel_height = lmm.toe_height = 1e9;
  lmm.max_speed = 0.15;
  long long frames = 0, agree = 0, on_ours = 0, on_lmm = 0;
  int clips = 0;
  for (auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".amc") continue;
    LoadOptions o;
    if (e.path().stem().string().rfind("35_", 0) == 0) o.skeleton = (e.path().parent_path() / "09.asf").string();
    JointMotion m = load_motion(e.path(), o);
    auto a = detect_contacts(m, ours), b = detect_contacts(m, lmm);
    for (size_t f = 0; f < a.size(); ++f)
      for (int k = 0; k < 4; ++k) {
        ++frames;
        agree += a[f][k] == b[f][k];
        on_ours += a[f][k];
        on_lmm += b[f][k];
      }
    ++clips;
  }
  if (frames == 0) fail({dir}, "no .amc clips found");
  std::printf("contact detectors over %d clips, %lld foot-frames at 60 fps\n", clips, frames);
  std::printf("  strider (heel < %.2f m, toe < %.2f m, speed < %.2f m/s): contact %.1f%% of foot-frames\n", ours.heel_height,
              ours.toe_height, ours.max_speed, 100.0 * on_ours / frames);
  std::printf("  LMM-style (speed < 0.15 m/s):                           contact %.1f%%\n", 100.0 * on_lmm / frames);
  std::printf("  agreement                                               %.1f%%\n", 100.0 * agree / frames);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  label_options_with_cli_flags();
  CLI::App app{"strider-bench: performance figures (printed, not asserted)"};
  app.require_subcommand(1);
  app.fallthrough();
  int threads = 0;
  app.add_option("--threads", threads, "threads (default: $STRIDER_THREADS, else the CPUs this process may use)")->check(kNonNegative);
  std::string size = "640x360", clip;
  int spp = 4, repeat = 9;
  auto* render = app.add_subcommand("render", "skeleton scene: renderer vs a raw Embree loop over the same rays");
  render->add_option("--size", size, "WIDTHxHEIGHT")->default_val("640x360");
  render->add_option("--spp", spp, "samples per pixel")->default_val(4);
  render->add_option("--repeat", repeat, "runs; the median is reported")->default_val(9);
  render->add_option("--clip", clip, "motion file to pose the skeleton from (default: a synthetic pose)");
  std::string contacts_dir = "../shared/mocap/cmu/asfamc";
  auto* contacts = app.add_subcommand("contacts", "agreement of the contact detector with a speed-only one on CMU clips");
  contacts->add_option("--data", contacts_dir, "folder of .amc clips")->default_val(contacts_dir);
  int batch = 32;
  bool no_torch = false;
  auto* nn = app.add_subcommand("nn", "TransformerAE/ConvAE forward ms, GFLOP/s, training windows/s (vs PyTorch)");
  nn->add_option("--batch", batch, "training batch")->default_val(32)->check(kPositive);
  nn->add_option("--repeat", repeat, "timed runs; the median is reported")->default_val(9);
  nn->add_flag("--no-torch", no_torch, "skip the PyTorch comparison");
  std::string dump_dir;
  auto* dump = app.add_subcommand("nn-dump", "write layer/model tensors for tools/torch_check.py");
  dump->add_option("DIR", dump_dir, "output folder")->required();
  std::string steps_dir = "../shared/mocap/cmu";
  auto* steps = app.add_subcommand("footsteps", "square-wave contacts from footstep parameters vs detected contacts");
  steps->add_option("--data", steps_dir, "folder of clips")->default_val(steps_dir);
  std::string steps_net = "models/footsteps.safetensors";
  steps->add_option("--net", steps_net, "FootstepNet for the gait-phase figures (\"\" to skip)")->default_val(steps_net);
  std::string synth_script = "scenes/demo.toml", synth_models = "models", synth_data = "../shared/mocap/cmu";
  bool no_nn = false;
  auto* synth = app.add_subcommand("synth", "control script → motion ms per synthesizer and stage (target 50 ms per 10 s)");
  synth->add_option("--script", synth_script, "control script")->default_val(synth_script);
  synth->add_option("--models", synth_models, "folder with footsteps.safetensors and the mappers")->default_val(synth_models);
  synth->add_option("--data", synth_data, "clips for the motion-matching database")->default_val(synth_data);
  int synth_repeat = 21;
  synth->add_option("--repeat", synth_repeat, "timed runs; the median is reported")->default_val(synth_repeat);
  synth->add_flag("--no-nn", no_nn, "skip motion matching (it reads the training clips)");
  std::string body_file = "smpl/strider_neutral.npz", body_data = "../shared/mocap/cmu";
  int body_repeat = 21;
  auto* body = app.add_subcommand("body", "skinning + normals and fitting ms per frame; fit error and skating on the test subjects");
  body->add_option("--body", body_file, "body .npz")->default_val(body_file);
  body->add_option("--data", body_data, "CMU folder (its test subjects are used)")->default_val(body_data);
  body->add_option("--repeat", body_repeat, "timed skinning runs")->default_val(body_repeat);
  std::string shot_file = "scenes/demo.toml";
  int shot_frames = 30;
  bool shot_demo = false;
  auto* shot = app.add_subcommand("shot", "body frames of a shot vs the render targets (rays/s, skinning share, fps, final s/frame)");
  shot->add_option("--shot", shot_file, "shot whose first synthesized subject is rendered")->default_val(shot_file);
  shot->add_option("--frames", shot_frames, "preview frames timed")->default_val(shot_frames)->check(CLI::Range(2, 600));
  shot->add_flag("--demo", shot_demo, "also render scenes/demo.toml end to end (about two minutes)");
  int threads_repeat = 5;
  std::string threads_data = "../shared/mocap/cmu", threads_models = "models", threads_only;
  auto* threads_cmd = app.add_subcommand("threads",
                                         "each stage and three commands with 1 and 2 threads, quiet and beside 2 and 4 "
                                         "busy processes (issue 14: at most 4x slower, 2 threads never slower)");
  threads_cmd
      ->add_option("--repeat", threads_repeat,
                   "timed runs per cell at least, more until it has run 0.3 s; 1 thread, 2 threads and 1 thread again take turns "
                   "(the second 1-thread arm gives the cell's noise floor, A/A, and the rounds a sign test, which needs 5 "
                   "to say 2 threads are slower); the median is reported")
      ->default_val(threads_repeat)
      ->check(kPositive);
  threads_cmd->add_option("--data", threads_data, "CMU folder (its asfamc/16_15.amc is used)")->default_val(threads_data);
  threads_cmd->add_option("--models", threads_models, "folder with the shipped networks")->default_val(threads_models);
  threads_cmd->add_option("--only", threads_only, "only the stages whose name contains this (e.g. \"training\")");
  CLI11_PARSE(app, argc, argv);
  try {
    set_thread_count(threads);
    int w = 0, h = 0;
    if (std::sscanf(size.c_str(), "%dx%d", &w, &h) != 2 || w < 16 || h < 16) fail({"", 0, "--size"}, "expected WIDTHxHEIGHT");
    if (*render) return bench_render(w, h, std::max(spp, 1), std::max(repeat, 1), clip);
    if (*contacts) return bench_contacts(contacts_dir);
    if (*nn) return bench::bench_nn(batch, std::max(repeat, 1), !no_torch);
    if (*dump) return bench::dump_nn(dump_dir);
    if (*steps) return bench::bench_footsteps(steps_dir, steps_net);
    if (*body) return bench::bench_body(body_file, body_data, std::max(body_repeat, 1));
    if (*shot) return bench::bench_shot(shot_file, shot_frames, shot_demo);
    if (*threads_cmd) return bench::bench_threads(threads_data, threads_models, threads_repeat, threads_only);
    if (*synth) return bench::bench_synth(synth_script, synth_models, synth_data, std::max(synth_repeat, 1), !no_nn);
  } catch (const InputError& e) {
    std::fprintf(stderr, "strider-bench: error: %s\n", printable(e.what()).c_str());
    return 2;
  }
  return 0;
}
