// Positional encodings added to a sequence x (B·T, d), rows b·T + t.
//   learned:    y = x + P[t], P (T_max, d) a parameter (zero init + small noise),
//               dP[t] += Σ_b dy[b·T + t]
//   sinusoidal: y = x + S[t], S[t, 2i] = sin(t/10000^(2i/d)), S[t, 2i+1] = cos(·)
#pragma once
#include <cmath>
#include <random>

#include "nn/tensor.h"

namespace strider::nn {

template <typename T>
Matrix<T> sinusoidal_table(int max_time, int dim) {
  Matrix<T> s(max_time, dim);
  for (int t = 0; t < max_time; ++t)
    for (int i = 0; i < dim; ++i) {
      double freq = std::pow(10000.0, -double(i - i % 2) / dim);
      s(t, i) = T(i % 2 == 0 ? std::sin(t * freq) : std::cos(t * freq));
    }
  return s;
}

template <typename T>
struct PositionalEncoding {
  bool learned = true;
  Param<T> table;  // learned: trainable; sinusoidal: fixed values, grad unused

  PositionalEncoding() = default;
  PositionalEncoding(const std::string& name, int max_time, int dim, bool learn) : learned(learn), table(name, max_time, dim) {
    if (!learned) table.value = sinusoidal_table<T>(max_time, dim);
  }

  // BERT-style N(0, 0.02²) init for the learned table.
  void init(std::mt19937_64& rng) {
    if (!learned) return;
    std::normal_distribution<double> n(0.0, 0.02);
    for (Eigen::Index i = 0; i < table.value.size(); ++i) table.value.data()[i] = T(n(rng));
  }

  void forward(const Matrix<T>& x, int batch, Matrix<T>& y) const {
    const int time = int(x.rows()) / batch;
    y.resize(x.rows(), x.cols());
    for (int b = 0; b < batch; ++b)
      y.middleRows(Eigen::Index(b) * time, time) = x.middleRows(Eigen::Index(b) * time, time) + table.value.topRows(time);
  }
  // dx = dy (identity), so only the table's gradient is accumulated here.
  void backward(const Matrix<T>& dy, int batch) { accumulate_grads(dy, batch); }
  void accumulate_grads(const Matrix<T>& dy, int batch) {
    if (!learned) return;
    const int time = int(dy.rows()) / batch;
    for (int b = 0; b < batch; ++b) table.grad.topRows(time) += dy.middleRows(Eigen::Index(b) * time, time);
  }
  void backward_input(const Matrix<T>&, int) const {}
};

}  // namespace strider::nn
