#include <gtest/gtest.h>

#include "nn/dropout.h"
#include "nn/gradcheck.h"
#include "nn/layernorm.h"
#include "nn/positional.h"

using namespace strider;
using test::MatrixD;

namespace {
}  // namespace

TEST(NnLayerNorm, NormalizesRowsAndMatchesFiniteDifferences) {
  nn::LayerNorm<double> ln("ln", 6);
  ln.gamma.value = test::random_matrix(1, 6, 1);
  ln.beta.value = test::random_matrix(1, 6, 2);
  MatrixD x = test::random_matrix(5, 6, 3, 2.0), w = test::random_matrix(5, 6, 4), y, dx;
  nn::LayerNorm<double> plain("p", 6);
  nn::LayerNorm<double>::Cache cache;
  plain.forward(x, y, cache);
  for (int r = 0; r < 5; ++r) {
    EXPECT_NEAR(y.row(r).mean(), 0, 1e-12);
    EXPECT_NEAR(std::sqrt(y.row(r).squaredNorm() / 6), 1, 1e-4);  // eps 1e-5 inside the root
  }
  auto loss = [&] {
    ln.forward(x, y, cache);
    return test::project(y, w);
  };
  ln.gamma.zero_grad();
  ln.beta.zero_grad();
  ln.forward(x, y, cache);
  MatrixD dx_input;
  const nn::LayerNorm<double>& frozen = ln;
  frozen.backward_input(w, dx_input, cache);
  EXPECT_EQ(ln.gamma.grad.cwiseAbs().maxCoeff() + ln.beta.grad.cwiseAbs().maxCoeff(), 0.0);
  ln.backward(w, dx, cache);
  EXPECT_LT(test::relative_error(dx, test::numeric_gradient(x, loss)), 1e-7);
  EXPECT_EQ(dx, dx_input);
  EXPECT_LT(test::relative_error(ln.gamma.grad, test::numeric_gradient(ln.gamma.value, loss)), 1e-8);
  EXPECT_LT(test::relative_error(ln.beta.grad, test::numeric_gradient(ln.beta.value, loss)), 1e-8);
}

TEST(NnDropout, ScalesSurvivorsIsIdentityAtInferenceAndRepeatsPerSeed) {
  nn::Dropout<double> d;
  nn::Dropout<double>::Cache cache, cache2;
  d.p = 0.25;
  MatrixD x = MatrixD::Ones(200, 50), y, y2, dx;
  d.forward(x, y, nullptr, cache);
  EXPECT_EQ(y, x);
  std::mt19937_64 a(5), b(5);
  d.forward(x, y, &a, cache);
  int zeros = int((y.array() == 0).count());
  EXPECT_NEAR(zeros / 10000.0, 0.25, 0.02);
  EXPECT_TRUE(((y.array() == 0) || (y.array() - 1 / 0.75).abs() < 1e-12).all());
  MatrixD w = test::random_matrix(200, 50, 6);
  d.backward(w, dx, cache);
  EXPECT_EQ(dx, w.cwiseProduct(cache.mask));
  nn::Dropout<double> d2;
  d2.p = 0.25;
  d2.forward(x, y2, &b, cache2);
  EXPECT_EQ(y, y2);
}

TEST(NnPositional, LearnedGradientSumsOverBatchAndSinusoidIsTheFormula) {
  nn::PositionalEncoding<double> pe("pos", 10, 4, true);
  std::mt19937_64 rng(1);
  pe.init(rng);
  const int batch = 3, time = 6;
  MatrixD x = test::random_matrix(batch * time, 4, 2), w = test::random_matrix(batch * time, 4, 3), y;
  auto loss = [&] {
    pe.forward(x, batch, y);
    return test::project(y, w);
  };
  pe.table.zero_grad();
  pe.backward(w, batch);
  EXPECT_LT(test::relative_error(pe.table.grad, test::numeric_gradient(pe.table.value, loss)), 1e-8);
  MatrixD s = nn::sinusoidal_table<double>(50, 8);
  EXPECT_NEAR(s(7, 0), std::sin(7.0), 1e-12);
  EXPECT_NEAR(s(7, 1), std::cos(7.0), 1e-12);
  EXPECT_NEAR(s(7, 4), std::sin(7.0 / std::pow(10000.0, 4.0 / 8)), 1e-12);
  EXPECT_NEAR(s(7, 5), std::cos(7.0 / std::pow(10000.0, 4.0 / 8)), 1e-12);
}
