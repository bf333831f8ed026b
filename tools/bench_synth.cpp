#include "tools/bench_synth.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <vector>

#include "control/script.h"
#include "core/log.h"
#include "core/parallel.h"
#include "motion/foot_lock.h"
#include "motion/replay_control.h"
#include "synth/model_registry.h"
#include "synth/synthesizer.h"

namespace strider::bench {

namespace {

double median_ms(int repeat, const std::function<void()>& f) {
  f();  // warm up: allocations, threads
  std::vector<double> ms;
  for (int i = 0; i < repeat; ++i) {
    auto t0 = std::chrono::steady_clock::now();
    f();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::nth_element(ms.begin(), ms.begin() + ms.size() / 2, ms.end());
  return ms[ms.size() / 2];
}

// Runs a shell command; its stdout, or "" when it fails or exits 77 (skip).
std::string run_quietly(const std::string& cmd, bool* skipped) {
  FILE* p = popen((cmd + " 2>/dev/null").c_str(), "r");
  if (!p) return "";
  std::string out;
  char buf[512];
  while (fgets(buf, sizeof buf, p)) out += buf;
  int rc = pclose(p);
  if (WIFEXITED(rc) && WEXITSTATUS(rc) == 77) *skipped = true;
  return WIFEXITED(rc) && WEXITSTATUS(rc) == 0 ? out : "";
}

double number_after(const std::string& text, const std::string& key) {
  size_t at = text.find(key + "=");
  return at == std::string::npos ? 0 : std::atof(text.c_str() + at + key.size() + 1);
}

// ONNX Runtime's forward of the same TransformerAE (tools/torch_check.py onnx
// exports it, tools/ort_bench.js times it with as many threads), beside
// strider's, timed before and after it so both see the same machine.
void compare_with_onnx_runtime(Autoencoder& tae, const std::filesystem::path& weights, int repeat) {
  const std::string src = STRIDER_SOURCE_DIR;
  const int threads = thread_count();
  MatrixF x = MatrixF::Random(240, kFeatures), z, y;
  std::unique_ptr<Autoencoder::Workspace> work = tae.make_workspace();
  tae.encode(x, 1, z, *work, nullptr);
  auto forward = [&] {
    tae.encode(x, 1, z, *work, nullptr);
    tae.decode(z, 1, y, *work, nullptr);
  };
  auto decode = [&] { tae.decode(z, 1, y, *work, nullptr); };
  const double f1 = median_ms(repeat, forward), d1 = median_ms(repeat, decode);

  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("strider-onnx-" + std::to_string(getpid()));
  bool skipped = false;
  std::string exported =
      run_quietly("/usr/bin/python3 '" + src + "/tools/torch_check.py' onnx '" + weights.string() + "' '" + dir.string() + "'", &skipped);
  std::string ort;
  if (!exported.empty()) {
    const char* node_path = std::getenv("NODE_PATH");
    std::string env = "NODE_PATH='" + src + "/build/ort/node_modules" + (node_path ? std::string(":") + node_path : "") + "'";
    ort = run_quietly(env + " node '" + src + "/tools/ort_bench.js' --threads " + std::to_string(threads) + " --repeat " +
                          std::to_string(std::max(repeat, 10)) + " '" + (dir / "tae_forward.onnx").string() + "' '" +
                          (dir / "tae_decoder.onnx").string() + "'",
                      &skipped);
  }
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  const double ort_forward = number_after(ort, "tae_forward_ms"), ort_decoder = number_after(ort, "tae_decoder_ms");
  if (ort_forward <= 0 || ort_decoder <= 0) {
    std::printf("ONNX Runtime: skipped (%s)\n",
                exported.empty() ? "needs Debian's python3-torch to export the model"
                                 : "needs onnxruntime-node: npm install --prefix build/ort --ignore-scripts onnxruntime-node");
    return;
  }
  // strider's figure is the mean of its medians just before and just after
  // ONNX Runtime's run, so both see the same machine.
  const double fwd = 0.5 * (f1 + median_ms(repeat, forward)), dec = 0.5 * (d1 + median_ms(repeat, decode));
  const std::string version = ort.substr(0, ort.find(','));
  std::printf(
      "TransformerAE, one 240-frame window, %d threads: forward %.2f ms vs %s %.2f ms (%.2fx its speed), "
      "decoder %.2f vs %.2f ms (%.2fx); target: forward >= 1.00x\n",
      threads, fwd, version.c_str(), ort_forward, ort_forward / fwd, dec, ort_decoder, ort_decoder / dec);
}

constexpr double kTargetMs = 50;               // issue 4: a 10 s script on this machine, raw pipeline
constexpr double kConstrainedTargetMs = 1000;  // issue 12: the same with the constrained refinement

}  // namespace

int bench_synth(const std::string& script, const std::string& models, const std::string& data, int repeat, bool with_nn) {
  ReplayLoader replay = [](const std::filesystem::path& clip, int) { return replay_control(clip); };
  ControlSignal signal = read_control_script(script, replay);
  MatrixF control = control_matrix(signal);
  const double seconds = signal.seconds(), scale = 10.0 / seconds;
  std::printf("synthesis of %s: %d frames (%.1f s), %d threads, median of %d runs\n", script.c_str(), signal.size(), seconds,
              thread_count(), repeat);
  std::printf("%-16s %10s %12s %10s  stages (ms): footsteps / mapper / decoder / blend+root\n", "synthesizer", "ms", "ms per 10 s",
              "target");
  for (const ModelKind& kind : model_kinds()) {
    std::error_code ec;
    if (!std::filesystem::exists(mapper_path(models, kind.name), ec)) continue;
    Pipeline p = load_pipeline(mapper_path(models, kind.name), std::filesystem::path(models) / "footsteps.safetensors");
    SynthesisOptions raw;
    raw.constrain.enabled = false;
    double total = median_ms(repeat, [&] { synthesize(p, control, raw); });
    double constrained = median_ms(std::max(1, repeat / 4), [&] { synthesize(p, control); });
    // Stages, each on its own, on the same input.
    FootstepParams g;
    Contacts c;
    double steps = median_ms(repeat, [&] {
      g = p.footsteps.predict(control);
      c = square_wave_contacts(g, 0.0);
    });
    Synthesis s = synthesize(p, control, raw);
    const int stride = p.autoencoder.model->latent_stride(), windows = int(s.window_starts.size());
    int padded = std::max(control.rows(), Eigen::Index(240));
    padded = (padded + stride - 1) / stride * stride;
    MatrixF in = MatrixF::Zero(padded, kMapperChannels), z, zw, y;
    ControlMapper::Work mapper_work;
    double mapper = median_ms(repeat, [&] { p.mapper.mapper.forward(in, 1, z, mapper_work); });
    zw = MatrixF::Zero(Eigen::Index(windows) * (240 / stride), z.cols());
    const Autoencoder& ae = *p.autoencoder.model;
    std::unique_ptr<Autoencoder::Workspace> work = ae.make_workspace();
    double decoder = median_ms(repeat, [&] { ae.decode(zw, windows, y, *work, nullptr); });
    MatrixF dy, dz;
    double backward = median_ms(repeat, [&] {
      ae.decode(zw, windows, y, *work, nullptr);
      dy = MatrixF::Ones(y.rows(), y.cols());
      ae.decode_input_gradient(dy, windows, dz, *work);
    });
    double rest = std::max(0.0, total - steps - mapper - decoder);
    double lock = median_ms(repeat, [&] {
      JointMotion world = integrate_features(s.features);
      lock_feet(world, feature_contacts(s.features));
      Features f = s.features;
      set_local_joints(f, world);
    });
    std::printf("%-16s %10.2f %12.2f %9.2fx  %.2f / %.2f / %.2f (%d windows) / %.2f; + foot locking %.2f\n", kind.label.c_str(), total,
                total * scale, total * scale / kTargetMs, steps, mapper, decoder, windows, rest, lock);
    const int iterations = SynthesisOptions{}.constrain.iterations;
    std::printf("%-16s %10.2f %12.2f %9.2fx  constrained (%d iterations); per window: decode %.2f ms, decode + backward %.2f ms\n",
                "  + refinement", constrained, constrained * scale, constrained * scale / kConstrainedTargetMs, iterations,
                decoder / windows, backward / windows);
  }
  {
    Pipeline p =
        load_pipeline(std::filesystem::path(models) / "tae_mapper.safetensors", std::filesystem::path(models) / "footsteps.safetensors");
    compare_with_onnx_runtime(*p.autoencoder.model, p.mapper.autoencoder, repeat);
  }
  if (with_nn) {
    SynthesizerPaths paths;
    paths.models = models;
    paths.data = data;
    paths.data_options.skeleton_for_subject["35"] = "09.asf";
    Synthesizer nn("nn", paths);
    double total = median_ms(std::max(1, repeat / 4), [&] { nn.synthesize(control); });
    std::printf("%-16s %10.2f %12.2f %9.2fx  (brute-force search every 10 frames)\n", "motion matching", total, total * scale,
                total * scale / kTargetMs);
  }
  std::printf("targets: a 10 s script in <= %.0f ms raw, <= %.0f ms with the refinement (ratio <= 1.00x)\n", kTargetMs,
              kConstrainedTargetMs);
  return 0;
}

}  // namespace strider::bench
