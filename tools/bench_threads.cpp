#include "tools/bench_threads.h"
#include "tools/bench_stats.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <random>
#include <vector>

#include "body/body_model.h"
#include "body/fit.h"
#include "body/skinning.h"
#include "control/script.h"
#include "core/error.h"
#include "core/parallel.h"
#include "motion/load.h"
#include "motion/replay_control.h"
#include "render/camera.h"
#include "render/embree_scene.h"
#include "render/renderer.h"
#include "shot/skeleton_scene.h"
#include "synth/model_file.h"
#include "synth/synthesize.h"
#include "synth/transformer_ae.h"

namespace strider::bench {
namespace {

using Clock = std::chrono::steady_clock;

// One stage's seconds with 1 thread, 2 threads and 1 thread again, the three
// taking turns run by run so that all see the same neighbours (this
// machine's load drifts within a minute); at least `repeat` runs each, and
// more until each has run 0.3 s, so that a 15 ms stage's median is not three
// samples' noise. The second 1-thread arm runs the same code as the first:
// how far the two medians fall apart (A/A) is the cell's noise floor, and
// the rounds give a sign test of 2 threads against 1 (tools/bench_stats.h).
struct Arms {
  double one = 0, two = 0, one_again = 0;
  TurnsSignTest turns;
};

Arms median_arms(int repeat, const std::function<void()>& f) {
  constexpr int kThreads[3] = {1, 2, 1};
  std::vector<double> s[3];
  double total[3] = {0, 0, 0};
  for (int threads : {1, 2}) {
    set_thread_count(threads);
    f();  // warm up: caches, the pool's threads
  }
  while (int(s[0].size()) < repeat || *std::min_element(total, total + 3) < 0.3) {
    for (int arm = 0; arm < 3; ++arm) {
      set_thread_count(kThreads[arm]);
      const auto t0 = Clock::now();
      f();
      const double t = std::chrono::duration<double>(Clock::now() - t0).count();
      s[arm].push_back(t);
      total[arm] += t;
    }
  }
  return {median(s[0]), median(s[1]), median(s[2]), sign_test_in_turns(s[0], s[1], s[2])};
}

// `n` processes that spin until stopped: the neighbours of a shared node.
struct BusyProcesses {
  std::vector<pid_t> pids;
  explicit BusyProcesses(int n) {
    for (int i = 0; i < n; ++i) {
      pid_t p = fork();
      if (p == 0) {
        volatile unsigned long x = 0;
        for (;;) x = x + 1;
      }
      if (p > 0) pids.push_back(p);
    }
    usleep(200000);  // let the scheduler see them
  }
  ~BusyProcesses() {
    for (pid_t p : pids) kill(p, SIGKILL);
    for (pid_t p : pids) waitpid(p, nullptr, 0);
  }
};

struct Stage {
  std::string name;
  std::function<void()> run;
  bool reference = false;  // an old way timed beside the new one: left out of the worst figures
};

std::string strider_binary() { return (std::filesystem::read_symlink("/proc/self/exe").parent_path() / "strider").string(); }

}  // namespace

int bench_threads(const std::string& data, const std::string& models, int repeat, const std::string& only) {
  namespace fs = std::filesystem;
  const fs::path clip_path = fs::path(data) / "asfamc" / "16_15.amc", body_path = "smpl/strider_neutral.npz";
  if (!fs::exists(clip_path)) fail(Where{clip_path.string(), 0, ""}, "needs the CMU clip 16_15 (../shared/mocap/cmu)");

  // Inputs, loaded once.
  Pipeline tae = load_pipeline(fs::path(models) / "tae_mapper.safetensors", fs::path(models) / "footsteps.safetensors");
  ReplayLoader replay = [](const fs::path& clip, int) { return replay_control(clip); };
  const MatrixF control = control_matrix(read_control_script("scenes/demo.toml", replay));
  ModelFile trainee = load_model(fs::path(models) / "tae.safetensors");
  MatrixF windows = MatrixF::Random(8 * 240, kFeatures);
  const BodyModel body = read_body_npz(body_path);
  const JointMotion clip = load_motion(clip_path);
  JointMotion short_clip = clip;
  short_clip.positions.resize(size_t(std::min(clip.frames(), 120)) * kJoints);
  const BodyShape shape = shape_body(body, {});
  const BodyFit fit = fit_body(body, short_clip);
  const int frame = clip.frames() / 2;
  std::vector<glm::vec3> targets;
  for (int f = 0; f < clip.frames(); ++f) targets.emplace_back(float(clip.at(f, kHips).x), 0.9f, float(clip.at(f, kHips).z));
  const Camera camera = follow_cameras(targets, clip.fps)[size_t(frame)];
  EmbreeScene scene(skeleton_frame_scene(clip, frame, {1, 1, 0, 0}, ground_path(clip)));
  RenderSettings rs;
  rs.width = 640;
  rs.height = 360;
  rs.spp = 4;
  const std::string strider = strider_binary(),
                    scratch = (fs::temp_directory_path() / ("strider-bench-threads-" + std::to_string(getpid()))).string();
  auto command = [&](const std::string& args) {
    return [&, args] {
      std::string cmd = strider + " -q --threads " + std::to_string(thread_count()) + " " + args + " > /dev/null 2>&1";
      if (std::system(cmd.c_str()) != 0) fail(Where{"", 0, "strider-bench threads"}, "failed: " + cmd);
    };
  };

  // One step of TAE training on a workspace kept from step to step, as
  // training keeps it; `grouped` false runs each pass over the whole batch at
  // once, the reference for the grouped passes (synth/transformer_ae.h).
  // One workspace per way and thread count: the groups a pass cuts its batch
  // into depend on the thread count, and the cells take turns.
  std::unique_ptr<Autoencoder::Workspace> works[2][2];
  for (auto& per_way : works)
    for (auto& w : per_way) w = trainee.model->make_workspace();
  auto training_step = [&](bool grouped) {
    auto* tae_model = dynamic_cast<TransformerAE*>(trainee.model.get());
    if (tae_model) tae_model->set_grouped(grouped);
    MatrixF z, y, dz;
    std::mt19937_64 rng(1);
    std::unique_ptr<Autoencoder::Workspace>& work = works[grouped ? 1 : 0][thread_count() > 1 ? 1 : 0];
    trainee.model->encode(windows, 8, z, *work, &rng);
    trainee.model->decode(z, 8, y, *work, &rng);
    trainee.model->decode_backward(y - windows, 8, dz, *work);
    trainee.model->encode_backward(dz, 8, *work);
    trainee.model->zero_grad();
    if (tae_model) tae_model->set_grouped(true);
  };

  std::vector<Stage> stages = {
      {"synthesis, 10 s TAE refined", [&] { synthesize(tae, control); }},
      {"training step, 8 TAE windows", [&] { training_step(true); }},
      {"training step, ungrouped (ref)", [&] { training_step(false); }, true},
      {"body fit, 120 frames", [&] { fit_body(body, short_clip); }},
      {"skinning, 30 frames",
       [&] {
         PosedBody posed;
         for (int i = 0; i < 30; ++i) pose_body(body, shape, fit.poses[size_t(i)], posed);
       }},
      {"render, 640x360 4 spp", [&] { render_image(scene, camera, rs, uint32_t(frame)); }},
      {"cmd: synth demo.toml", command("synth scenes/demo.toml --models " + models + " -o " + scratch + ".npz")},
      {"cmd: export 16_15 .glb", command("export " + clip_path.string() + " -o " + scratch + ".glb")},
      {"cmd: view --body, 1 frame",
       command("view " + clip_path.string() + " --body --frames 200:200 --strip-only -o " + scratch + "-view")},
  };

  if (!only.empty()) {
    std::erase_if(stages, [&](const Stage& s) { return s.name.find(only) == std::string::npos; });
    if (stages.empty()) fail(Where{"", 0, "--only"}, "no stage's name contains \"" + only + "\"");
  }

  const int busy_counts[3] = {0, 2, 4};
  std::vector<std::array<Arms, 3>> arms(stages.size());  // [stage][condition]
  std::printf("threads benchmark: %s; 1 thread, 2 threads and 1 thread again in turn, median of at least %d runs (and 0.3 s) per cell\n",
              describe_threads().c_str(), repeat);
  for (int c = 0; c < 3; ++c) {
    BusyProcesses busy(busy_counts[c]);
    for (size_t s = 0; s < stages.size(); ++s) arms[s][size_t(c)] = median_arms(repeat, stages[s].run);
    std::fprintf(stderr, "  %d busy processes: done\n", busy_counts[c]);
  }
  set_thread_count(0);
  std::error_code ec;
  fs::remove(scratch + ".glb", ec);
  fs::remove(scratch + ".npz", ec);
  fs::remove_all(scratch + "-view", ec);

  std::printf("%-30s %9s %9s %9s %9s %9s %9s %10s %9s %7s\n", "stage (ms)", "quiet 1T", "quiet 2T", "2 busy 1T", "2 busy 2T", "4 busy 1T",
              "4 busy 2T", "4 busy / q", "2T / 1T", "A / A");
  double worst_slowdown = 0, worst_ratio = 0;
  for (size_t s = 0; s < stages.size(); ++s) {
    // A cell's 1-thread time is the mean of its two 1-thread medians; its
    // A/A the larger of their two ratios, how far two arms of the same code
    // fall apart.
    double one[3], two[3], ratio = 0, aa = 0;
    for (int c = 0; c < 3; ++c) {
      const Arms& t = arms[s][size_t(c)];
      one[c] = 0.5 * (t.one + t.one_again);
      two[c] = t.two;
      const double r = two[c] / one[c], a = std::max(t.one / t.one_again, t.one_again / t.one);
      ratio = std::max(ratio, r);
      aa = std::max(aa, a);
    }
    // Slowdown: the default (2 threads) beside four busy processes against
    // the best quiet time. 2T/1T and A/A: the worst over the three conditions.
    const double slowdown = two[2] / std::min(one[0], two[0]);
    if (!stages[s].reference) {
      worst_slowdown = std::max(worst_slowdown, slowdown);
      worst_ratio = std::max(worst_ratio, ratio);
    }
    std::printf("%-30s %9.1f %9.1f %9.1f %9.1f %9.1f %9.1f %9.2fx %8.2fx %6.2fx\n", stages[s].name.c_str(), one[0] * 1e3, two[0] * 1e3,
                one[1] * 1e3, two[1] * 1e3, one[2] * 1e3, two[2] * 1e3, slowdown, ratio, aa);
  }
  // The sign test per cell: in how many rounds 2 threads ran the slowest of
  // the round's three runs; starred where that is unlikely (p < 0.01) if 2
  // threads ran like 1. By chance alone a whole run's 21 cells star one in
  // at most about one run of five.
  constexpr double kStarP = 0.01;
  int slower_cells = 0;
  std::printf("\nrounds in which 2 threads were the slowest of the round's three runs (1T, 2T, 1T again) / rounds;\n"
              "* where that is unlikely (p < %.2f, sign test, chance 1/3 a round) were 2 threads no slower than 1\n", kStarP);
  std::printf("%-30s %9s %9s %9s\n", "stage", "quiet", "2 busy", "4 busy");
  for (size_t s = 0; s < stages.size(); ++s) {
    std::printf("%-30s", stages[s].name.c_str());
    for (int c = 0; c < 3; ++c) {
      const TurnsSignTest& t = arms[s][size_t(c)].turns;
      const bool star = t.p_slower < kStarP;
      if (star && !stages[s].reference) ++slower_cells;
      std::printf(" %5d/%-2d%s", t.b_slowest, t.rounds, star ? "*" : " ");
    }
    std::printf("\n");
  }
  std::printf(
      "\nworst (the reference rows aside) slowdown beside 4 busy processes: %.2fx (fair share about 3x, bound 4x); worst 2T/1T: %.2fx "
      "(bound 1.00x); cells where 2 threads are slower than 1 by the sign test: %d\n",
      worst_slowdown, worst_ratio, slower_cells);
  return 0;
}

}  // namespace strider::bench
