// Pre-LN transformer encoder layer (Xiong et al. 2020):
//   a = x + SelfAttention(LN1(x))          (skipped when attention is off)
//   y = a + W2·GELU(W1·LN2(a) + b1) + b2   (feed-forward, hidden ff)
// With attention off the layer is a per-frame residual feed-forward block:
// the "impact of self-attention" ablation (thesis §4.3.3).
#pragma once
#include <random>
#include <vector>

#include "nn/activations.h"
#include "nn/attention.h"
#include "nn/layernorm.h"
#include "nn/linear.h"

namespace strider::nn {

template <typename T>
struct EncoderLayer {
  bool use_attention = true;
  LayerNorm<T> ln1, ln2;
  SelfAttention<T> attn;
  Linear<T> fc1, fc2;
  struct Cache {  // x itself is the caller's
    typename LayerNorm<T>::Cache ln1, ln2;
    typename SelfAttention<T>::Cache attn;
    Matrix<T> n1, a_out, a, n2, h, g, f_out;  // forward
    Matrix<T> dg, dh, dn2, dn, dn1;           // backward: d g, d h, d n2, d a, d n1
  };

  EncoderLayer() = default;
  EncoderLayer(const std::string& name, int d, int heads, int ff, bool attention)
      : use_attention(attention),
        ln1(name + ".ln1", d),
        ln2(name + ".ln2", d),
        attn(name + ".attn", d, heads),
        fc1(name + ".fc1", d, ff),
        fc2(name + ".fc2", ff, d) {}

  void init(std::mt19937_64& rng) {
    attn.init(rng);
    fc1.init(rng);
    fc2.init(rng);
  }

  void forward(const Matrix<T>& x, int batch, Matrix<T>& y, Cache& c) const {
    if (use_attention) {
      ln1.forward(x, c.n1, c.ln1);
      attn.forward(c.n1, batch, c.a_out, c.attn);
      c.a = x + c.a_out;
    } else {
      c.a = x;
    }
    ln2.forward(c.a, c.n2, c.ln2);
    fc1.forward(c.n2, c.h);
    gelu_forward(c.h, c.g);
    fc2.forward(c.g, c.f_out);
    y = c.a + c.f_out;
  }

  // dy → dx (may alias nothing the layer keeps).
  void backward(const Matrix<T>& x, const Matrix<T>& dy, int batch, Matrix<T>& dx, Cache& c) {
    backward_input(x, dy, batch, dx, c);
    for (const GradTerm<T>& t : grad_terms(x, dy, c)) t.accumulate(*t.x, *t.dy, batch);
  }
  // Keeps every gradient its parameter half takes in the cache, each in a
  // buffer of its own (grad_terms).
  void backward_input(const Matrix<T>& x, const Matrix<T>& dy, int batch, Matrix<T>& dx, Cache& c) const {
    fc2.backward_input(c.g, dy, &c.dg);
    gelu_backward(c.h, c.dg, c.dh);
    fc1.backward_input(c.n2, c.dh, &c.dn2);
    ln2.backward_input(c.dn2, c.dn, c.ln2);  // dn = d a from the FFN branch
    c.dn += dy;                              // plus the residual
    if (!use_attention) {
      dx = c.dn;
      return;
    }
    attn.backward_input(c.n1, c.dn, batch, &c.dn1, c.attn);
    ln1.backward_input(c.dn1, dx, c.ln1);
    dx += c.dn;
  }
  // The parameter half of backward, after backward_input over the same x and
  // dy (nn/grad_terms.h).
  std::vector<GradTerm<T>> grad_terms(const Matrix<T>&, const Matrix<T>& dy, const Cache& c) {
    std::vector<GradTerm<T>> t = {grad_term(fc2, &c.g, &dy), grad_term(fc1, &c.n2, &c.dh), grad_term(ln2, &c.ln2.xhat, &c.dn2)};
    if (!use_attention) return t;
    for (GradTerm<T>& a : attn.grad_terms(c.n1, c.dn, c.attn)) t.push_back(std::move(a));
    t.push_back(grad_term(ln1, &c.ln1.xhat, &c.dn1));
    return t;
  }

  void params(std::vector<Param<T>*>& out) {
    if (use_attention) {
      out.insert(out.end(), {&ln1.gamma, &ln1.beta});
      attn.params(out);
    }
    out.insert(out.end(), {&ln2.gamma, &ln2.beta, &fc1.weight, &fc1.bias, &fc2.weight, &fc2.bias});
  }
};

}  // namespace strider::nn
