#include "tools/bench_synth.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <vector>

#include "control/script.h"
#include "core/log.h"
#include "motion/foot_lock.h"
#include "motion/replay_control.h"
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

constexpr double kTargetMs = 50;           // issue 4: a 10 s script on this machine, raw pipeline
constexpr double kConstrainedTargetMs = 1000;  // issue 12: the same with the constrained refinement

}  // namespace

int bench_synth(const std::string& script, const std::string& models, const std::string& data, int repeat, bool with_nn) {
  ReplayLoader replay = [](const std::filesystem::path& clip, int) { return replay_control(clip); };
  ControlSignal signal = read_control_script(script, replay);
  MatrixF control = control_matrix(signal);
  const double seconds = signal.seconds(), scale = 10.0 / seconds;
  std::printf("synthesis of %s: %d frames (%.1f s), %d threads, median of %d runs\n", script.c_str(), signal.size(), seconds,
              omp_get_max_threads(), repeat);
  std::printf("%-16s %10s %12s %10s  stages (ms): footsteps / mapper / decoder / blend+root\n", "synthesizer", "ms",
              "ms per 10 s", "target");
  for (const char* kind : {"tae", "convae"}) {
    Pipeline p = load_pipeline(std::filesystem::path(models) / (std::string(kind) + "_mapper.safetensors"),
                               std::filesystem::path(models) / "footsteps.safetensors");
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
    double mapper = median_ms(repeat, [&] { p.mapper.mapper.forward(in, 1, z); });
    zw = MatrixF::Zero(Eigen::Index(windows) * (240 / stride), z.cols());
    double decoder = median_ms(repeat, [&] { p.autoencoder.model->decode(zw, windows, y, nullptr); });
    MatrixF dy, dz;
    double backward = median_ms(repeat, [&] {
      p.autoencoder.model->decode(zw, windows, y, nullptr);
      dy = MatrixF::Ones(y.rows(), y.cols());
      p.autoencoder.model->decode_backward(dy, windows, dz);
    });
    p.autoencoder.model->zero_grad();
    double rest = std::max(0.0, total - steps - mapper - decoder);
    double lock = median_ms(repeat, [&] {
      JointMotion world = integrate_features(s.features);
      lock_feet(world, feature_contacts(s.features));
      Features f = s.features;
      set_local_joints(f, world);
    });
    std::printf("%-16s %10.2f %12.2f %9.2fx  %.2f / %.2f / %.2f (%d windows) / %.2f; + foot locking %.2f\n",
                p.name == "tae" ? "TransformerAE" : "ConvAE", total, total * scale, total * scale / kTargetMs, steps, mapper,
                decoder, windows, rest, lock);
    const int iterations = SynthesisOptions{}.constrain.iterations;
    std::printf("%-16s %10.2f %12.2f %9.2fx  constrained (%d iterations); per window: decode %.2f ms, decode + backward %.2f ms\n",
                "  + refinement", constrained, constrained * scale,
                constrained * scale / kConstrainedTargetMs, iterations, decoder / windows, backward / windows);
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
