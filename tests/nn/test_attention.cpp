#include <gtest/gtest.h>

#include <cmath>

#include "nn/attention.h"
#include "nn/gradcheck.h"
#include "nn/transformer.h"

using namespace strider;
using test::MatrixD;

namespace {

// Attention written the slow way, from the definition, one output at a time.
MatrixD naive_attention(const nn::SelfAttention<double>& a, const MatrixD& x, int batch, const MatrixD* mask) {
  const int time = int(x.rows()) / batch, d = a.dim, dh = d / a.heads;
  MatrixD qkv = x * a.qkv.weight.value.transpose();
  qkv.rowwise() += a.qkv.bias.value.row(0);
  MatrixD cat = MatrixD::Zero(x.rows(), d);
  for (int b = 0; b < batch; ++b)
    for (int h = 0; h < a.heads; ++h)
      for (int i = 0; i < time; ++i) {
        std::vector<double> s(static_cast<size_t>(time));
        double mx = -INFINITY;
        for (int j = 0; j < time; ++j) {
          double dot = 0;
          for (int c = 0; c < dh; ++c) dot += qkv(b * time + i, h * dh + c) * qkv(b * time + j, d + h * dh + c);
          s[size_t(j)] = dot / std::sqrt(double(dh)) + (mask ? (*mask)(i, j) : 0.0);
          mx = std::max(mx, s[size_t(j)]);
        }
        double z = 0;
        for (auto& v : s) z += (v = std::exp(v - mx));
        for (int j = 0; j < time; ++j)
          for (int c = 0; c < dh; ++c) cat(b * time + i, h * dh + c) += s[size_t(j)] / z * qkv(b * time + j, 2 * d + h * dh + c);
      }
  MatrixD y = cat * a.proj.weight.value.transpose();
  y.rowwise() += a.proj.bias.value.row(0);
  return y;
}

nn::SelfAttention<double> make_attention(int d, int heads, uint64_t seed) {
  nn::SelfAttention<double> a("a", d, heads);
  std::mt19937_64 rng(seed);
  a.init(rng);
  return a;
}
}  // namespace

TEST(NnAttention, MatchesNaiveReferenceWithAndWithoutMask) {
  const int batch = 2, time = 5, d = 8;
  auto a = make_attention(d, 2, 1);
  MatrixD x = test::random_matrix(batch * time, d, 2), y;
  nn::SelfAttention<double>::Cache cache;
  a.forward(x, batch, y, cache);
  EXPECT_LT((y - naive_attention(a, x, batch, nullptr)).cwiseAbs().maxCoeff(), 1e-12);
  MatrixD causal = MatrixD::Zero(time, time);
  for (int i = 0; i < time; ++i)
    for (int j = i + 1; j < time; ++j) causal(i, j) = -1e9;
  a.mask = &causal;
  a.forward(x, batch, y, cache);
  EXPECT_LT((y - naive_attention(a, x, batch, &causal)).cwiseAbs().maxCoeff(), 1e-12);
  // With a causal mask the first frame only sees itself: changing later frames leaves it alone.
  MatrixD x2 = x, y2;
  x2.row(3) *= 2;
  a.forward(x2, batch, y2, cache);
  EXPECT_LT((y.row(0) - y2.row(0)).norm(), 1e-12);
}

TEST(NnAttention, GradientsMatchFiniteDifferences) {
  const int batch = 2, time = 4, d = 6;
  auto a = make_attention(d, 3, 3);
  MatrixD x = test::random_matrix(batch * time, d, 4), w = test::random_matrix(batch * time, d, 5), y, dx, dx_input;
  nn::SelfAttention<double>::Cache cache;
  auto loss = [&] {
    nn::SelfAttention<double>::Cache scratch;
    a.forward(x, batch, y, scratch);
    return test::project(y, w);
  };
  std::vector<nn::Param<double>*> params;
  a.params(params);
  for (auto* p : params) p->zero_grad();
  a.forward(x, batch, y, cache);
  const nn::SelfAttention<double>& frozen = a;
  frozen.backward_input(x, w, batch, &dx_input, cache);
  for (auto* p : params) EXPECT_EQ(p->grad.cwiseAbs().maxCoeff(), 0.0) << "backward_input touched " << p->name;
  a.backward(x, w, batch, &dx, cache);
  EXPECT_LT(test::relative_error(dx, test::numeric_gradient(x, loss)), 1e-7);
  EXPECT_EQ(dx, dx_input);
  for (auto* p : params) EXPECT_LT(test::relative_error(p->grad, test::numeric_gradient(p->value, loss)), 1e-7) << p->name;
}

TEST(NnTransformer, EncoderLayerGradientsMatchFiniteDifferences) {
  for (bool attention : {true, false}) {
    const int batch = 2, time = 4, d = 8;
    nn::EncoderLayer<double> layer("l", d, 2, 12, attention);
    std::mt19937_64 rng(6);
    layer.init(rng);
    std::vector<nn::Param<double>*> params;
    layer.params(params);
    for (auto* p : params)
      if (p->name.find("ln") != std::string::npos)
        p->value = test::random_matrix(1, d, 7).array() * 0.3 + (p->name.find("weight") != std::string::npos ? 1.0 : 0.0);
    MatrixD x = test::random_matrix(batch * time, d, 8), w = test::random_matrix(batch * time, d, 9), y, dx, dx_input;
    nn::EncoderLayer<double>::Cache cache;
    auto loss = [&] {
      nn::EncoderLayer<double>::Cache scratch;
      layer.forward(x, batch, y, scratch);
      return test::project(y, w);
    };
    for (auto* p : params) p->zero_grad();
    layer.forward(x, batch, y, cache);
    const nn::EncoderLayer<double>& frozen = layer;
    frozen.backward_input(x, w, batch, dx_input, cache);
    for (auto* p : params) EXPECT_EQ(p->grad.cwiseAbs().maxCoeff(), 0.0) << "backward_input touched " << p->name;
    layer.backward(x, w, batch, dx, cache);
    EXPECT_LT(test::relative_error(dx, test::numeric_gradient(x, loss)), 1e-7) << "attention " << attention;
    EXPECT_EQ(dx, dx_input);
    for (auto* p : params) EXPECT_LT(test::relative_error(p->grad, test::numeric_gradient(p->value, loss)), 1e-7) << p->name;
  }
}
