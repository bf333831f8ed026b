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
  // caches (x itself is the caller's) and gradient workspaces
  Matrix<T> n1, a_out, a, n2, h, g, f_out, dn, dtmp, dh;

  EncoderLayer() = default;
  EncoderLayer(const std::string& name, int d, int heads, int ff, bool attention)
      : use_attention(attention), ln1(name + ".ln1", d), ln2(name + ".ln2", d), attn(name + ".attn", d, heads),
        fc1(name + ".fc1", d, ff), fc2(name + ".fc2", ff, d) {}

  void init(std::mt19937_64& rng) {
    attn.init(rng);
    fc1.init(rng);
    fc2.init(rng);
  }

  void forward(const Matrix<T>& x, int batch, Matrix<T>& y) {
    if (use_attention) {
      ln1.forward(x, n1);
      attn.forward(n1, batch, a_out);
      a = x + a_out;
    } else {
      a = x;
    }
    ln2.forward(a, n2);
    fc1.forward(n2, h);
    gelu_forward(h, g);
    fc2.forward(g, f_out);
    y = a + f_out;
  }

  // dy → dx (may alias nothing the layer keeps).
  void backward(const Matrix<T>& x, const Matrix<T>& dy, int batch, Matrix<T>& dx) {
    fc2.backward(g, dy, &dtmp);     // dtmp = d g
    gelu_backward(h, dtmp, dh);     // dh = d h
    fc1.backward(n2, dh, &dtmp);    // dtmp = d n2
    ln2.backward(dtmp, dn);         // dn = d a from the FFN branch
    dn += dy;                       // plus the residual
    if (!use_attention) {
      dx = dn;
      return;
    }
    attn.backward(n1, dn, batch, &dtmp);  // dtmp = d n1
    ln1.backward(dtmp, dx);
    dx += dn;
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
