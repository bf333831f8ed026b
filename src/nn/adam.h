// Adam with decoupled weight decay (AdamW, Loshchilov & Hutter 2019) and
// global gradient-norm clipping. Deterministic: no randomness, fixed order.
#pragma once
#include <cmath>
#include <vector>

#include "nn/tensor.h"

namespace strider::nn {

struct AdamConfig {
  double lr = 1e-3, beta1 = 0.9, beta2 = 0.999, eps = 1e-8;
  double weight_decay = 0;  // decoupled: θ -= lr·wd·θ
  double clip_norm = 0;     // 0: no clipping
};

template <typename T>
class Adam {
 public:
  explicit Adam(AdamConfig config) : c_(config) {}

  // Returns the gradient norm before clipping.
  double step(const std::vector<Param<T>*>& params) {
    double norm2 = 0;
    for (auto* p : params) norm2 += double(p->grad.squaredNorm());
    double norm = std::sqrt(norm2);
    T scale = (c_.clip_norm > 0 && norm > c_.clip_norm) ? T(c_.clip_norm / norm) : T(1);
    ++t_;
    T b1 = T(c_.beta1), b2 = T(c_.beta2);
    T corr1 = T(1 - std::pow(c_.beta1, t_)), corr2 = T(1 - std::pow(c_.beta2, t_));
    T lr = T(c_.lr), eps = T(c_.eps), wd = T(c_.weight_decay);
    for (auto* p : params) {
      auto g = p->grad.array() * scale;
      p->m.array() = b1 * p->m.array() + (T(1) - b1) * g;
      p->v.array() = b2 * p->v.array() + (T(1) - b2) * g * g;
      if (wd > 0) p->value.array() -= lr * wd * p->value.array();
      p->value.array() -= lr * (p->m.array() / corr1) / ((p->v.array() / corr2).sqrt() + eps);
    }
    return norm;
  }
  long steps() const { return t_; }
  void set_steps(long t) { t_ = t; }  // resuming from a checkpoint
  void set_lr(double lr) { c_.lr = lr; }

 private:
  AdamConfig c_;
  long t_ = 0;
};

}  // namespace strider::nn
