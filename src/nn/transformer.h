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

  // dy → dx (may alias nothing the layer keeps). Written once, over a
  // mutable layer (each part's parameter half right after its input half,
  // while its rows are in the CPU's caches) or a const one (input halves
  // only, every gradient a parameter half takes left in the cache for
  // grad_terms).
  void backward(const Matrix<T>& x, const Matrix<T>& dy, int batch, Matrix<T>& dx, Cache& c) { backward_impl(*this, x, dy, batch, dx, c); }
  void backward_input(const Matrix<T>& x, const Matrix<T>& dy, int batch, Matrix<T>& dx, Cache& c) const {
    backward_impl(*this, x, dy, batch, dx, c);
  }
  template <class Self>
  static void backward_impl(Self& self, const Matrix<T>&, const Matrix<T>& dy, int batch, Matrix<T>& dx, Cache& c) {
    // grad_terms, after an input-only pass, reads d n2 and d n1, so that
    // pass keeps them apart; a mutable one is done with each as it goes and
    // writes both into d g's buffer: a smaller working set (`strider
    // --threads 1 train tae` 2-3% faster).
    Matrix<T>& dn2 = std::is_const_v<Self> ? c.dn2 : c.dg;
    Matrix<T>& dn1 = std::is_const_v<Self> ? c.dn1 : c.dg;
    backward_through(self.fc2, c.g, dy, &c.dg);
    gelu_backward(c.h, c.dg, c.dh);
    backward_through(self.fc1, c.n2, c.dh, &dn2);
    backward_through(self.ln2, dn2, c.dn, c.ln2);  // dn = d a from the FFN branch
    c.dn += dy;                                      // plus the residual
    if (!self.use_attention) {
      dx = c.dn;
      return;
    }
    backward_through(self.attn, c.n1, c.dn, batch, &dn1, c.attn);
    backward_through(self.ln1, dn1, dx, c.ln1);
    dx += c.dn;
  }
  // The parameter halves backward_input left out, over the same x and dy
  // (nn/grad_terms.h).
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
