#include "synth/control_mapper.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "core/check.h"
#include "core/error.h"
#include "nn/activations.h"
#include "synth/latent_lowpass.h"
#include "synth/model_registry.h"

namespace strider {

ControlMapperConfig mapper_config_for(const Autoencoder& model, int context) {
  ControlMapperConfig c;
  c.latent = model.latent_channels();
  c.stride = model.latent_stride();
  c.context = context;
  const ModelKind* kind = find_model_kind(model.kind());
  c.relu_output = kind && kind->nonnegative_latent;
  return c;
}

ControlMapper::ControlMapper(ControlMapperConfig config) : c_(std::move(config)) {
  int in = c_.inputs();
  for (size_t i = 0; i <= c_.hidden.size(); ++i) {
    int out = i < c_.hidden.size() ? c_.hidden[i] : c_.latent;
    layers_.emplace_back("mlp." + std::to_string(i), in, out);
    in = out;
  }
}

void ControlMapper::init(uint64_t seed) {
  std::mt19937_64 rng(seed);
  for (auto& l : layers_) l.init(rng);
}

nlohmann::json ControlMapper::config_json() const {
  return {{"kind", "controlmapper"},        {"latent", c_.latent}, {"stride", c_.stride},
          {"context", c_.context},          {"hidden", c_.hidden}, {"relu_output", c_.relu_output},
          {"latent_sigma", c_.latent_sigma}};
}

std::vector<nn::Param<float>*> ControlMapper::params() {
  std::vector<nn::Param<float>*> out;
  for (auto& l : layers_) {
    out.push_back(&l.weight);
    out.push_back(&l.bias);
  }
  return out;
}

void ControlMapper::forward(const MatrixF& x, int batch, MatrixF& z, Work& w, const std::vector<double>* step_sigma) const {
  const int time = int(x.rows()) / batch, steps = time / c_.stride, frames = c_.frames();
  STRIDER_CHECK(x.cols() == kMapperChannels && time * batch == x.rows() && steps * c_.stride == time,
                "mapper input must be (batch·T, 7) with T a multiple of the stride " + std::to_string(c_.stride));
  // Gather each step's frames and context: row b·S + s.
  w.acts.resize(layers_.size());
  w.pre.resize(layers_.size());
  MatrixF& in = w.acts[0];
  in.resize(Eigen::Index(batch) * steps, c_.inputs());
  for (int b = 0; b < batch; ++b)
    for (int s = 0; s < steps; ++s) {
      float* row = in.row(Eigen::Index(b) * steps + s).data();
      for (int f = 0; f < frames; ++f) {
        int t = std::clamp(s * c_.stride - c_.context + f, 0, time - 1);
        const float* src = x.row(Eigen::Index(b) * time + t).data();
        std::copy(src, src + kMapperChannels, row + f * kMapperChannels);
      }
    }
  w.batch = batch;
  const bool smooth = c_.latent_sigma > 0;
  STRIDER_CHECK(!step_sigma || (smooth && batch == 1 && Eigen::Index(step_sigma->size()) == steps),
                "a per-step σ needs a mapper with a low-pass, one sequence and one σ per latent step");
  w.step_sigma = step_sigma ? *step_sigma : std::vector<double>{};
  for (size_t i = 0; i < layers_.size(); ++i) {
    layers_[i].forward(w.acts[i], w.pre[i]);
    bool last = i + 1 == layers_.size();
    MatrixF& out = last ? (smooth ? w.raw : z) : w.acts[i + 1];
    if (!last || c_.relu_output)
      nn::relu_forward(w.pre[i], out);
    else
      out = w.pre[i];
  }
  if (!smooth) return;
  if (step_sigma)
    smooth_rows(w.raw, *step_sigma, z);
  else
    smooth_time(w.raw, batch, c_.latent_sigma / c_.stride, z);
}

void ControlMapper::backward(const MatrixF& dz, Work& w) {
  if (!w.step_sigma.empty())
    smooth_rows_backward(dz, w.step_sigma, w.grad);
  else if (c_.latent_sigma > 0)
    smooth_time_backward(dz, w.batch, c_.latent_sigma / c_.stride, w.grad);
  else
    w.grad = dz;
  for (size_t i = layers_.size(); i-- > 0;) {
    bool last = i + 1 == layers_.size();
    if (!last || c_.relu_output) {
      nn::relu_backward(w.pre[i], w.grad, w.grad_in);
      w.grad.swap(w.grad_in);
    }
    layers_[i].backward(w.acts[i], w.grad, i > 0 ? &w.grad_in : nullptr);
    if (i > 0) w.grad.swap(w.grad_in);
  }
}

MatrixF mapper_inputs(const MatrixF& normalized_features) {
  MatrixF x = normalized_features.middleCols(kMapperFirstChannel, kMapperChannels);
  // Saturate the control (not the contacts) at the training range; NaN → the mean.
  for (Eigen::Index t = 0; t < x.rows(); ++t)
    for (int k = 0; k < 3; ++k) {
      float& v = x(t, k);
      v = std::isfinite(v) ? std::clamp(v, -kMapperControlLimit, kMapperControlLimit)
                           : (std::isnan(v) ? 0.f : std::copysign(kMapperControlLimit, v));
    }
  return x;
}

}  // namespace strider
