// Plain buffers for the network stack: row-major Eigen matrices whose rows
// are samples (batch × time flattened) and columns features. Every layer is a
// forward/backward pair over these, templated on the scalar so gradient
// checks run in double and training in float. Knows nothing about motion.
//
// Weights apart from working state (Holden's nnet / nnet_evaluation, llm.c's
// parameters and activations): a layer holds only its parameters; what a
// pass keeps for its backward lives in the layer's `Cache`, which the caller
// owns. forward is const, so one loaded model serves many threads, each with
// its own caches. backward accumulates the parameter gradients (training);
// backward_input, same arguments, const, gives only the input gradient
// (inference that differentiates through a frozen, shared network). A batch
// cut into groups defers the parameter half to the end (nn/grad_terms.h).
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace strider::nn {

// Rows per task in row-wise loops on the pool (core/parallel.h): fixed, so
// the split never depends on the thread count.
constexpr long kRowGrain = 128;

template <typename T>
using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
template <typename T>
using Vector = Eigen::Matrix<T, 1, Eigen::Dynamic, Eigen::RowMajor>;

// A trainable tensor with its gradient and Adam moments.
template <typename T>
struct Param {
  std::string name;
  Matrix<T> value, grad, m, v;
  // The shape files and PyTorch see (e.g. a bias is (out), a Conv1d weight
  // (out, in, K)); empty means (rows, cols).
  std::vector<int64_t> dims;

  Param() = default;
  Param(std::string n, Eigen::Index rows, Eigen::Index cols)
      : name(std::move(n)),
        value(Matrix<T>::Zero(rows, cols)),
        grad(Matrix<T>::Zero(rows, cols)),
        m(Matrix<T>::Zero(rows, cols)),
        v(Matrix<T>::Zero(rows, cols)) {}
  void zero_grad() { grad.setZero(); }
  std::vector<int64_t> shape() const { return dims.empty() ? std::vector<int64_t>{int64_t(value.rows()), int64_t(value.cols())} : dims; }
};

// A composite layer writes its backward once, as a template over `Self`:
// through a mutable layer this calls each part's backward (training), through
// a const one its backward_input.
template <class Layer, class... Args>
void backward_through(Layer& layer, Args&&... args) {
  if constexpr (std::is_const_v<Layer>)
    layer.backward_input(std::forward<Args>(args)...);
  else
    layer.backward(std::forward<Args>(args)...);
}

}  // namespace strider::nn
