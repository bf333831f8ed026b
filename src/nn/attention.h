// Multi-head self-attention (Vaswani et al. 2017) over sequences of equal length.
//   x (B·T, d) → qkv = x·Wqkvᵀ + b (B·T, 3d), columns [Q | K | V], head h owns
//   columns h·dh .. h·dh+dh of each, dh = d/H.
//   per (b, h): S = Q·Kᵀ/√dh + M (T, T),  P = softmax_rows(S),  O = P·V
//   y = concat_h(O)·Woᵀ + bo (B·T, d)
// M is an optional additive mask (T, T): 0 to attend, −∞ (or large negative) to block.
// backward per (b, h): dP = dO·Vᵀ, dV = Pᵀ·dO, dS = P ⊙ (dP − rowsum(dP ⊙ P)),
//   dQ = dS·K/√dh, dK = dSᵀ·Q/√dh.
// The (b, h) pairs run in parallel (core/parallel.h) and write disjoint
// blocks, so results do not depend on the thread count.
#pragma once
#include <cmath>
#include <random>
#include <tuple>
#include <vector>

#include "core/parallel.h"
#include "nn/grad_terms.h"
#include "nn/linear.h"

namespace strider::nn {

template <typename T>
struct SelfAttention {
  Linear<T> qkv, proj;
  int heads = 1, dim = 0;
  const Matrix<T>* mask = nullptr;  // (T, T) additive, or none
  struct Cache {
    Matrix<T> qkv_out, probs, att;  // forward: (B·T, 3d), (B·H·T, T), (B·T, d)
    Matrix<T> dqkv, datt;           // backward workspaces
  };

  SelfAttention() = default;
  SelfAttention(const std::string& name, int d, int h) : qkv(name + ".qkv", d, 3 * d), proj(name + ".proj", d, d), heads(h), dim(d) {}

  void init(std::mt19937_64& rng) {
    qkv.init(rng);
    proj.init(rng);
  }

  // The (T, dh) block of sequence b starting at column `col`.
  static auto head(const Matrix<T>& m, int b, int col, int time, int dh) { return m.block(Eigen::Index(b) * time, col, time, dh); }
  // Pair bh = b·H + h: its Q, K, V blocks (T, dh) and its probabilities (T, T).
  template <class Probs>
  static auto head_blocks(const Matrix<T>& qkv_out, Probs& probs, int bh, int heads, int dim, int time) {
    const int b = bh / heads, h = bh % heads, dh = dim / heads;
    return std::tuple{head(qkv_out, b, h * dh, time, dh), head(qkv_out, b, dim + h * dh, time, dh),
                      head(qkv_out, b, 2 * dim + h * dh, time, dh), probs.block(Eigen::Index(bh) * time, 0, time, time)};
  }

  void forward(const Matrix<T>& x, int batch, Matrix<T>& y, Cache& c) const {
    Matrix<T>&qkv_out = c.qkv_out, &probs = c.probs, &att = c.att;
    const int time = int(x.rows()) / batch, dh = dim / heads;
    const T scale = T(1) / std::sqrt(T(dh));
    qkv.forward(x, qkv_out);
    probs.resize(Eigen::Index(batch) * heads * time, time);
    att.resize(x.rows(), dim);
    parallel_for(
        batch * heads, 1,
        [&](long bh0, long) {
          const int bh = int(bh0), b = bh / heads, h = bh % heads;
          auto [q, k, v, p] = head_blocks(qkv_out, probs, bh, heads, dim, time);
          block_nt(q, k, p, scale);
          if (mask) p += *mask;
          for (int r = 0; r < time; ++r) {
            auto row = p.row(r);
            T mx = row.maxCoeff();
            row = (row.array() - mx).exp();
            row /= row.sum();
          }
          block_nn(p, v, att.block(b * time, h * dh, time, dh), T(1));
        },
        Chunks::Short);
    proj.forward(att, y);
  }

  void backward(const Matrix<T>& x, const Matrix<T>& dy, int batch, Matrix<T>* dx, Cache& c) { backward_impl(*this, x, dy, batch, dx, c); }
  void backward_input(const Matrix<T>& x, const Matrix<T>& dy, int batch, Matrix<T>* dx, Cache& c) const {
    backward_impl(*this, x, dy, batch, dx, c);
  }
  // The parameter halves backward_input left out, over the same x and dy
  // (nn/grad_terms.h): the projections'.
  std::vector<GradTerm<T>> grad_terms(const Matrix<T>& x, const Matrix<T>& dy, const Cache& c) {
    return {grad_term(proj, &c.att, &dy), grad_term(qkv, &x, &c.dqkv)};
  }

  // Written once over a mutable or const Self (nn/tensor.h); d(qkv) and
  // d(att) stay in the cache for grad_terms.
  template <class Self>
  static void backward_impl(Self& self, const Matrix<T>& x, const Matrix<T>& dy, int batch, Matrix<T>* dx, Cache& c) {
    const Matrix<T>&qkv_out = c.qkv_out, &probs = c.probs;
    Matrix<T>&dqkv = c.dqkv, &datt = c.datt;
    const int heads = self.heads, dim = self.dim, time = int(x.rows()) / batch, dh = dim / heads;
    const T scale = T(1) / std::sqrt(T(dh));
    backward_through(self.proj, c.att, dy, &datt);
    dqkv.resize(x.rows(), 3 * dim);
    parallel_for(
        batch * heads, 1,
        [&](long bh0, long) {
          const int bh = int(bh0), b = bh / heads, h = bh % heads;
          const auto [q, k, v, p] = head_blocks(qkv_out, probs, bh, heads, dim, time);
          auto dout = datt.block(b * time, h * dh, time, dh);
          auto dv = dqkv.block(b * time, 2 * dim + h * dh, time, dh);
          dv.setZero();
          block_tn_add(p, dout, dv, T(1));
          Matrix<T> ds(time, time);  // dP, then dS in place
          block_nt(dout, v, ds, T(1));
          for (int r = 0; r < time; ++r) {
            T dot = ds.row(r).dot(p.row(r));
            ds.row(r) = (ds.row(r).array() - dot) * p.row(r).array();
          }
          block_nn(ds, k, dqkv.block(b * time, h * dh, time, dh), scale);
          auto dk = dqkv.block(b * time, dim + h * dh, time, dh);
          dk.setZero();
          block_tn_add(ds, q, dk, scale);
        },
        Chunks::Short);
    backward_through(self.qkv, x, dqkv, dx);
  }

  void params(std::vector<Param<T>*>& out) { out.insert(out.end(), {&qkv.weight, &qkv.bias, &proj.weight, &proj.bias}); }
};

}  // namespace strider::nn
