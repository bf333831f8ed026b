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
    Matrix<T> dn, dtmp, dh;                   // backward workspaces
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
  void backward(const Matrix<T>& x, const Matrix<T>& dy, int batch, Matrix<T>& dx, Cache& c) { backward_impl(*this, x, dy, batch, dx, c); }
  void backward_input(const Matrix<T>& x, const Matrix<T>& dy, int batch, Matrix<T>& dx, Cache& c) const {
    backward_impl(*this, x, dy, batch, dx, c);
  }

  template <class Self>
  static void backward_impl(Self& self, const Matrix<T>&, const Matrix<T>& dy, int batch, Matrix<T>& dx, Cache& c) {
    backward_through(self.fc2, c.g, dy, &c.dtmp);     // dtmp = d g
    gelu_backward(c.h, c.dtmp, c.dh);                 // dh = d h
    backward_through(self.fc1, c.n2, c.dh, &c.dtmp);  // dtmp = d n2
    backward_through(self.ln2, c.dtmp, c.dn, c.ln2);  // dn = d a from the FFN branch
    c.dn += dy;                                       // plus the residual
    if (!self.use_attention) {
      dx = c.dn;
      return;
    }
    backward_through(self.attn, c.n1, c.dn, batch, &c.dtmp, c.attn);  // dtmp = d n1
    backward_through(self.ln1, c.dtmp, dx, c.ln1);
    dx += c.dn;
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
