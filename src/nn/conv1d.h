// 1-D convolution over time with "same" padding, as im2col + one GEMM.
//   x (B·T, in) rows b·T + t,  W (out, in·K) in PyTorch's (out, in, K) layout,
//   b (1, out),  y (B·T, out):  y[b,t,o] = b[o] + Σ_{i,k} W[o,i,k] · x[b, t+k−P, i],
//   P = (K−1)/2, zero outside [0, T).
// As a linear operator A (without bias), forward is y = A·x + b and the data
// gradient is Aᵀ·dy. The ConvAE's tied decoder (Holden 2016) is exactly Aᵀ:
// the encoder's weights reflected in time and transposed, so `transpose_*`
// exposes it, with its own weight gradient.
#pragma once
#include <cmath>
#include <random>

#include "core/parallel.h"
#include "nn/gemm.h"
#include "nn/tensor.h"

namespace strider::nn {

// cols (B·T, in·K), column i·K + k holds x[b, t+k−P, i].
template <typename T>
void im2col(const Matrix<T>& x, int batch, int kernel, Matrix<T>& cols) {
  const int rows = int(x.rows()), in = int(x.cols()), time = rows / batch, pad = (kernel - 1) / 2;
  cols.resize(rows, in * kernel);
  parallel_for(
      rows, kRowGrain,
      [&](long r0, long r1) {
        for (int r = int(r0); r < int(r1); ++r) {
          const int b = r / time, t = r % time;
          T* out = cols.row(r).data();
          for (int k = 0; k < kernel; ++k) {
            const int s = t + k - pad;
            if (s < 0 || s >= time) {
              for (int i = 0; i < in; ++i) out[i * kernel + k] = T(0);
            } else {
              const T* src = x.row(b * time + s).data();
              for (int i = 0; i < in; ++i) out[i * kernel + k] = src[i];
            }
          }
        }
      },
      Chunks::Short);
}

// The adjoint of im2col: x[b, s, i] = Σ over (t, k) with t+k−P = s of cols[b·T+t, i·K+k].
template <typename T>
void col2im(const Matrix<T>& cols, int batch, int kernel, int in, Matrix<T>& x) {
  const int rows = int(cols.rows()), time = rows / batch, pad = (kernel - 1) / 2;
  x.setZero(rows, in);
  parallel_for(
      rows, kRowGrain,
      [&](long r0, long r1) {
        for (int r = int(r0); r < int(r1); ++r) {  // gather form: each output row is written by one task
          const int b = r / time, s = r % time;
          T* dst = x.row(r).data();
          for (int k = 0; k < kernel; ++k) {
            const int t = s - k + pad;
            if (t < 0 || t >= time) continue;
            const T* src = cols.row(b * time + t).data();
            for (int i = 0; i < in; ++i) dst[i] += src[i * kernel + k];
          }
        }
      },
      Chunks::Short);
}

template <typename T>
struct Conv1d {
  Param<T> weight, bias;
  int in = 0, out = 0, kernel = 1;
  struct Cache {
    Matrix<T> cols;          // forward: im2col(x)
    Matrix<T> tcols, dcols;  // workspaces
  };

  Conv1d() = default;
  Conv1d(const std::string& name, int in_ch, int out_ch, int k)
      : weight(name + ".weight", out_ch, in_ch * k), bias(name + ".bias", 1, out_ch), in(in_ch), out(out_ch), kernel(k) {
    weight.dims = {out_ch, in_ch, k};
    bias.dims = {out_ch};
  }

  // PyTorch's default: U(±1/sqrt(in·K)).
  void init(std::mt19937_64& rng) {
    double bound = 1.0 / std::sqrt(double(in * kernel));
    std::uniform_real_distribution<double> u(-bound, bound);
    for (Eigen::Index i = 0; i < weight.value.size(); ++i) weight.value.data()[i] = T(u(rng));
    for (Eigen::Index i = 0; i < bias.value.size(); ++i) bias.value.data()[i] = T(u(rng));
  }

  // y = A·x + b. Keeps im2col(x) for backward.
  void forward(const Matrix<T>& x, int batch, Matrix<T>& y, Cache& c) const {
    im2col(x, batch, kernel, c.cols);
    gemm_nt(c.cols, weight.value, y);
    y.rowwise() += bias.value.row(0);
  }
  void backward(const Matrix<T>& dy, int batch, Matrix<T>* dx, Cache& c) {
    gemm_tn_add(dy, c.cols, weight.grad);
    bias.grad.row(0) += dy.colwise().sum();
    backward_input(dy, batch, dx, c);
  }
  void backward_input(const Matrix<T>& dy, int batch, Matrix<T>* dx, Cache& c) const {
    if (!dx) return;
    gemm_nn(dy, weight.value, c.dcols);
    col2im(c.dcols, batch, kernel, in, *dx);
  }

  // y = Aᵀ·h, h (B·T, out) → y (B·T, in). No bias (the caller subtracts it first).
  void transpose_forward(const Matrix<T>& h, int batch, Matrix<T>& y, Cache& c) const {
    gemm_nn(h, weight.value, c.dcols);
    col2im(c.dcols, batch, kernel, in, y);
  }
  // Given the h of transpose_forward and dy (B·T, in): dW += hᵀ·im2col(dy), dh = A·dy.
  void transpose_backward(const Matrix<T>& h, const Matrix<T>& dy, int batch, Matrix<T>* dh, Cache& c) {
    im2col(dy, batch, kernel, c.tcols);
    gemm_tn_add(h, c.tcols, weight.grad);
    if (dh) gemm_nt(c.tcols, weight.value, *dh);
  }
  void transpose_backward_input(const Matrix<T>&, const Matrix<T>& dy, int batch, Matrix<T>* dh, Cache& c) const {
    if (!dh) return;
    im2col(dy, batch, kernel, c.tcols);
    gemm_nt(c.tcols, weight.value, *dh);
  }
};

}  // namespace strider::nn
