#include "tools/bench_nn.h"
#include "tools/bench_stats.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <vector>

#include "core/error.h"
#include "core/files.h"
#include "core/parallel.h"
#include "core/safetensors.h"
#include "nn/adam.h"
#include "nn/gemm_kernels.h"
#include "nn/loss.h"
#include "nn/transformer.h"
#include "synth/conv_ae.h"
#include "synth/model_file.h"
#include "synth/transformer_ae.h"

namespace strider::bench {

namespace {

using Clock = std::chrono::steady_clock;
constexpr int kTime = 240;

MatrixF random_windows(int batch, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> n(0.f, 1.f);
  MatrixF x(batch * kTime, kFeatures);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = n(rng);
  return x;
}

// Multiply-adds ×2 of one window's forward pass.
double tae_flops(const TransformerAEConfig& c) {
  const double T = kTime, d = c.dim, f = c.ff, L = c.latent, F = kFeatures;
  double layer = 2 * T * d * 3 * d + 2 * 2 * T * T * d + 2 * T * d * d + 2 * 2 * T * d * f;
  double ffn_only = 2 * 2 * T * d * f;
  double enc = (c.encoder_attention ? layer : ffn_only) * c.encoder_layers, dec = layer * c.decoder_layers;
  return 2 * T * F * d + enc + 2 * T * d * L + 2 * T * L * d + dec + 2 * T * d * F;
}
double convae_flops(const ConvAEConfig& c) { return 2 * 2.0 * kTime * kFeatures * c.kernel * c.channels; }

struct Speed {
  double forward_ms = 0, gflops = 0, train_wps = 0;
};

Speed measure(Autoencoder& model, double flops, int batch, int repeat) {
  Speed s;
  MatrixF x1 = random_windows(1, 1), y, z1;
  std::unique_ptr<Autoencoder::Workspace> work = model.make_workspace();
  auto forward = [&] {
    model.encode(x1, 1, z1, *work, nullptr);
    model.decode(z1, 1, y, *work, nullptr);
  };
  forward();  // warm up the workspace
  std::vector<double> times;
  for (int r = 0; r < repeat * 5; ++r) {
    auto t0 = Clock::now();
    forward();
    times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  s.forward_ms = median(times);
  s.gflops = flops / (s.forward_ms * 1e6);
  MatrixF xb = random_windows(batch, 2), z, dy, dz;
  auto params = model.params();
  nn::Adam<float> adam({1e-4});
  std::mt19937_64 rng(3);
  times.clear();
  for (int r = 0; r < repeat + 1; ++r) {
    auto t0 = Clock::now();
    model.zero_grad();
    model.encode(xb, batch, z, *work, &rng);
    model.decode(z, batch, y, *work, &rng);
    nn::mse_loss(y, xb, dy);
    model.decode_backward(dy, batch, dz, *work);
    model.encode_backward(dz, batch, *work);
    model.regularize();
    adam.step(params);
    if (r > 0) times.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  s.train_wps = batch / median(times);
  return s;
}

// Runs tools/torch_check.py bench; returns its stdout ("" when torch is missing).
std::string run_torch_bench(int batch, int repeat) {
  std::string script = std::string(STRIDER_SOURCE_DIR) + "/tools/torch_check.py";
  std::string cmd =
      "/usr/bin/python3 " + script + " bench --batch " + std::to_string(batch) + " --repeat " + std::to_string(repeat) + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return "";
  std::string out;
  char buf[512];
  while (fgets(buf, sizeof buf, p)) out += buf;
  int rc = pclose(p);
  if (WIFEXITED(rc) && WEXITSTATUS(rc) == 77) return "";
  return out;
}

double find_number(const std::string& text, const std::string& key) {
  size_t at = text.find(key + "=");
  return at == std::string::npos ? 0 : std::atof(text.c_str() + at + key.size() + 1);
}

}  // namespace

int bench_nn(int batch, int repeat, bool torch) {
  std::printf("network stack, %d threads (TBB), Eigen %d.%d.%d, float32, build %s, matrix products on %s kernels\n", thread_count(),
              EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION, STRIDER_BUILD_ARCH, nn::gemm_kernels<float>().isa);
  TransformerAEConfig tc;
  TransformerAE tae(tc);
  tae.init(1);
  ConvAEConfig cc;
  ConvAE cae(cc);
  cae.init(1);
  Speed st = measure(tae, tae_flops(tc), batch, repeat);
  Speed sc = measure(cae, convae_flops(cc), batch, repeat);
  std::printf("%-28s %10s %10s %14s\n", "model", "fwd ms/win", "GFLOP/s", "train win/s");
  std::printf("%-28s %10.2f %10.1f %14.1f   (%lld params, %.2f GFLOP/window)\n", "TransformerAE d128 2+2 h4", st.forward_ms, st.gflops,
              st.train_wps, (long long)tae.parameter_count(), tae_flops(tc) / 1e9);
  std::printf("%-28s %10.2f %10.1f %14.1f   (%lld params, %.2f GFLOP/window)\n", "ConvAE 256x25", sc.forward_ms, sc.gflops, sc.train_wps,
              (long long)cae.parameter_count(), convae_flops(cc) / 1e9);
  std::printf("targets (TransformerAE): forward <= 5 ms/window, training >= 50 windows/s at batch %d\n", batch);
  if (!torch) return 0;
  std::string out = run_torch_bench(batch, repeat);
  if (out.empty()) {
    std::printf("PyTorch: not installed (apt-get install python3-torch), comparison skipped\n");
    return 0;
  }
  std::printf("%s", out.c_str());
  double tf = find_number(out, "tae_forward_ms"), tt = find_number(out, "tae_train_wps");
  double cf = find_number(out, "convae_forward_ms"), ct = find_number(out, "convae_train_wps");
  if (tf > 0 && tt > 0)
    std::printf("ratio strider/PyTorch: TransformerAE forward %.1fx faster, training %.1fx faster\n", tf / st.forward_ms,
                st.train_wps / tt);
  if (cf > 0 && ct > 0)
    std::printf("ratio strider/PyTorch: ConvAE forward %.1fx faster, training %.1fx faster\n", cf / sc.forward_ms, sc.train_wps / ct);
  return 0;
}

int dump_nn(const std::string& dir) {
  ensure_directory(dir);
  std::mt19937_64 rng(11);
  auto put = [](SafeTensors& st, const std::string& name, const MatrixF& m) {
    st.tensors[name] = st_float32(m.data(), {int64_t(m.rows()), int64_t(m.cols())});
  };
  const int batch = 2, time = 16, d = 32;
  MatrixF x = random_windows(1, 5).topRows(batch * time).leftCols(d);
  // One pre-LN encoder layer: parameters, input, output, dL/dy (= w), dL/dx and parameter grads.
  {
    nn::EncoderLayer<float> layer("layer", d, 4, 64, true);
    layer.init(rng);
    MatrixF y, dx, w = random_windows(1, 6).topRows(batch * time).leftCols(d);
    std::vector<nn::Param<float>*> ps;
    layer.params(ps);
    for (auto* p : ps) p->zero_grad();
    nn::EncoderLayer<float>::Cache cache;
    layer.forward(x, batch, y, cache);
    layer.backward(x, w, batch, dx, cache);
    SafeTensors st;
    for (auto* p : ps) {
      st.tensors[p->name] = st_float32(p->value.data(), p->shape());
      st.tensors["grad." + p->name] = st_float32(p->grad.data(), p->shape());
    }
    put(st, "x", x);
    put(st, "y", y);
    put(st, "dy", w);
    put(st, "dx", dx);
    st.metadata["batch"] = std::to_string(batch);
    st.metadata["heads"] = "4";
    write_safetensors(std::filesystem::path(dir) / "encoder_layer.safetensors", st);
  }
  // Whole models, inference mode: weights file + input + output + MSE gradients.
  for (std::string kind : {"tae", "convae"}) {
    std::unique_ptr<Autoencoder> model;
    if (kind == "tae")
      model = std::make_unique<TransformerAE>(TransformerAEConfig{});
    else
      model = std::make_unique<ConvAE>(ConvAEConfig{});
    model->init(7);
    Normalization norm;
    norm.mean.assign(kFeatures, 0.f);
    norm.std.assign(kFeatures, 1.f);
    save_model(std::filesystem::path(dir) / (kind + ".safetensors"), *model, norm, {});
    MatrixF xm = random_windows(2, 8), z, y, dy, dz;
    model->zero_grad();
    std::unique_ptr<Autoencoder::Workspace> work = model->make_workspace();
    model->encode(xm, 2, z, *work, nullptr);
    model->decode(z, 2, y, *work, nullptr);
    float loss = nn::mse_loss(y, xm, dy);
    model->decode_backward(dy, 2, dz, *work);
    model->encode_backward(dz, 2, *work);
    SafeTensors st;
    put(st, "x", xm);
    put(st, "y", y);
    for (auto* p : model->params()) st.tensors["grad." + p->name] = st_float32(p->grad.data(), p->shape());
    st.metadata["loss"] = std::to_string(loss);
    write_safetensors(std::filesystem::path(dir) / (kind + "_io.safetensors"), st);
  }
  std::printf("wrote encoder_layer, tae, convae tensors to %s\n", dir.c_str());
  return 0;
}

}  // namespace strider::bench
