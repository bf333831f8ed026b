#include <gtest/gtest.h>

#include "nn/conv1d.h"
#include "nn/gradcheck.h"
#include "nn/pool.h"

using namespace strider;
using test::MatrixD;

namespace {

nn::Conv1d<double> make_conv(int in, int out, int k, uint64_t seed) {
  nn::Conv1d<double> c("c", in, out, k);
  std::mt19937_64 rng(seed);
  c.init(rng);
  return c;
}
}  // namespace

// y[b,t,o] = b[o] + Σ W[o,i,k] x[b,t+k−P,i], written out as loops.
TEST(NnConv1d, ForwardMatchesDirectSum) {
  const int batch = 2, time = 7, in = 3, out = 4, k = 5, pad = 2;
  auto conv = make_conv(in, out, k, 1);
  nn::Conv1d<double>::Cache cache;
  MatrixD x = test::random_matrix(batch * time, in, 2), y;
  conv.forward(x, batch, y, cache);
  for (int b = 0; b < batch; ++b)
    for (int t = 0; t < time; ++t)
      for (int o = 0; o < out; ++o) {
        double s = conv.bias.value(0, o);
        for (int i = 0; i < in; ++i)
          for (int j = 0; j < k; ++j) {
            int src = t + j - pad;
            if (src >= 0 && src < time) s += conv.weight.value(o, i * k + j) * x(b * time + src, i);
          }
        EXPECT_NEAR(y(b * time + t, o), s, 1e-12);
      }
}

TEST(NnConv1d, GradientsMatchFiniteDifferences) {
  for (int k : {1, 3, 4, 25}) {
    const int batch = 2, time = 9;
    auto conv = make_conv(3, 5, k, 3);
    nn::Conv1d<double>::Cache cache;
    MatrixD x = test::random_matrix(batch * time, 3, 4), w = test::random_matrix(batch * time, 5, 5), y, dx;
    auto loss = [&] {
      conv.forward(x, batch, y, cache);
      return test::project(y, w);
    };
    conv.weight.zero_grad();
    conv.bias.zero_grad();
    conv.forward(x, batch, y, cache);
    conv.backward(w, batch, &dx, cache);
    EXPECT_LT(test::relative_error(dx, test::numeric_gradient(x, loss)), 1e-8) << "kernel " << k;
    EXPECT_LT(test::relative_error(conv.weight.grad, test::numeric_gradient(conv.weight.value, loss)), 1e-8);
    EXPECT_LT(test::relative_error(conv.bias.grad, test::numeric_gradient(conv.bias.value, loss)), 1e-8);
  }
}

// The tied decoder is the adjoint: <A x, h> = <x, Aᵀ h> for any x, h.
TEST(NnConv1d, TransposeIsTheAdjoint) {
  const int batch = 3, time = 8;
  auto conv = make_conv(4, 6, 5, 6);
  nn::Conv1d<double>::Cache cache;
  conv.bias.value.setZero();
  MatrixD x = test::random_matrix(batch * time, 4, 7), h = test::random_matrix(batch * time, 6, 8), ax, ath;
  conv.forward(x, batch, ax, cache);
  conv.transpose_forward(h, batch, ath, cache);
  EXPECT_NEAR(ax.cwiseProduct(h).sum(), x.cwiseProduct(ath).sum(), 1e-10);
}

TEST(NnConv1d, TransposeGradientsMatchFiniteDifferences) {
  const int batch = 2, time = 6;
  auto conv = make_conv(3, 4, 3, 9);
  nn::Conv1d<double>::Cache cache;
  MatrixD h = test::random_matrix(batch * time, 4, 10), w = test::random_matrix(batch * time, 3, 11), y, dh;
  auto loss = [&] {
    conv.transpose_forward(h, batch, y, cache);
    return test::project(y, w);
  };
  conv.weight.zero_grad();
  conv.transpose_forward(h, batch, y, cache);
  const nn::Conv1d<double>& frozen = conv;
  MatrixD dh_input;
  frozen.transpose_backward_input(h, w, batch, &dh_input, cache);
  EXPECT_EQ(conv.weight.grad.cwiseAbs().maxCoeff(), 0.0) << "the input gradient alone touched the weights";
  conv.transpose_backward(h, w, batch, &dh, cache);
  EXPECT_LT(test::relative_error(dh, test::numeric_gradient(h, loss)), 1e-8);
  EXPECT_EQ(dh, dh_input);
  EXPECT_LT(test::relative_error(conv.weight.grad, test::numeric_gradient(conv.weight.value, loss)), 1e-8);
}

TEST(NnPool, MaxPoolPicksTheLargerAndRoutesGradients) {
  MatrixD x(4, 2), y, dx;
  x << 1, 5, 3, 2, -1, 0, -2, 7;
  nn::MaxPool2<double> pool;
  nn::MaxPool2<double>::Cache cache;
  pool.forward(x, y, cache);
  MatrixD want(2, 2);
  want << 3, 5, -1, 7;
  EXPECT_EQ(y, want);
  MatrixD w = test::random_matrix(2, 2, 1);
  auto loss = [&] {
    pool.forward(x, y, cache);
    return test::project(y, w);
  };
  pool.forward(x, y, cache);
  pool.backward(w, dx, cache);
  EXPECT_LT(test::relative_error(dx, test::numeric_gradient(x, loss)), 1e-8);
}

TEST(NnPool, UnpoolInferenceIsTheExpectationAndTrainingPicksOneSlot) {
  MatrixD h = test::random_matrix(5, 3, 2), y, dh;
  nn::Unpool2<double> up;
  nn::Unpool2<double>::Cache cache;
  up.forward(h, y, nullptr, cache);
  for (int j = 0; j < 5; ++j)
    for (int c = 0; c < 3; ++c) {
      EXPECT_DOUBLE_EQ(y(2 * j, c), h(j, c) / 2);
      EXPECT_DOUBLE_EQ(y(2 * j + 1, c), h(j, c) / 2);
    }
  MatrixD w = test::random_matrix(10, 3, 3);
  auto infer = [&] {
    up.forward(h, y, nullptr, cache);
    return test::project(y, w);
  };
  up.forward(h, y, nullptr, cache);
  up.backward(w, dh, cache);
  EXPECT_LT(test::relative_error(dh, test::numeric_gradient(h, infer)), 1e-8);

  std::mt19937_64 rng(4);
  up.forward(h, y, &rng, cache);
  for (int j = 0; j < 5; ++j)
    for (int c = 0; c < 3; ++c) {
      bool first = y(2 * j, c) == h(j, c) && y(2 * j + 1, c) == 0;
      bool second = y(2 * j + 1, c) == h(j, c) && y(2 * j, c) == 0;
      EXPECT_TRUE(first != second) << "exactly one slot holds the value";
    }
  up.backward(w, dh, cache);
  std::vector<uint8_t> keep = cache.slot;
  for (int j = 0; j < 5; ++j)
    for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(dh(j, c), w(2 * j + keep[size_t(j * 3 + c)], c));
}
