#include <gtest/gtest.h>

#include "nn/activations.h"
#include "nn/adam.h"
#include "nn/grad_terms.h"
#include "nn/gradcheck.h"
#include "nn/linear.h"
#include "nn/loss.h"

using namespace strider;
using test::MatrixD;

namespace {
// A fixed random projection turns any layer output into a scalar loss.
}  // namespace

TEST(NnLinear, ForwardMatchesDefinition) {
  nn::Linear<double> lin("l", 3, 2);
  lin.weight.value << 1, 2, 3, -1, 0, 4;
  lin.bias.value << 0.5, -0.5;
  MatrixD x(1, 3), y;
  x << 1, 1, 2;
  lin.forward(x, y);
  EXPECT_DOUBLE_EQ(y(0, 0), 1 + 2 + 6 + 0.5);
  EXPECT_DOUBLE_EQ(y(0, 1), -1 + 0 + 8 - 0.5);
}

// nn/grad_terms.h: a term held by each of three groups of rows runs once over
// all their rows, stacked in group order, and gives the bits of the layer's
// backward over the whole batch; one group runs on its own matrices.
TEST(NnGradTerms, GroupsOfRowsGiveTheWholeBatchGradient) {
  nn::Linear<float> whole("l", 24, 40), grouped("l", 24, 40);
  std::mt19937_64 rng(3);
  whole.init(rng);
  grouped.weight.value = whole.weight.value, grouped.bias.value = whole.bias.value;
  const Eigen::Index rows[3] = {96, 96, 37};
  nn::Matrix<float> x = nn::Matrix<float>::Random(229, 24), dy = nn::Matrix<float>::Random(229, 40), dx;
  whole.backward(x, dy, &dx);
  std::vector<nn::Matrix<float>> xs, dys;
  for (Eigen::Index g = 0, r0 = 0; g < 3; r0 += rows[g++]) xs.push_back(x.middleRows(r0, rows[g])), dys.push_back(dy.middleRows(r0, rows[g]));
  std::vector<std::vector<nn::GradTerm<float>>> groups;
  for (size_t g = 0; g < 3; ++g) groups.push_back({nn::grad_term(grouped, &xs[g], &dys[g])});
  std::vector<nn::Matrix<float>> stacked;
  nn::accumulate_grad_terms(groups, 3, stacked);
  EXPECT_EQ(grouped.weight.grad, whole.weight.grad);
  EXPECT_EQ(grouped.bias.grad, whole.bias.grad);
  EXPECT_GT(whole.weight.grad.cwiseAbs().maxCoeff(), 0.f);

  grouped.weight.zero_grad(), grouped.bias.zero_grad();
  nn::accumulate_grad_terms(std::vector<std::vector<nn::GradTerm<float>>>{{nn::grad_term(grouped, &x, &dy)}}, 1, stacked);
  EXPECT_EQ(grouped.weight.grad, whole.weight.grad);
  EXPECT_EQ(grouped.bias.grad, whole.bias.grad);
}

TEST(NnLinear, GradientsMatchFiniteDifferences) {
  nn::Linear<double> lin("l", 5, 4);
  std::mt19937_64 rng(7);
  lin.init(rng);
  MatrixD x = test::random_matrix(6, 5, 1), w = test::random_matrix(6, 4, 2), y, dx;
  auto loss = [&] {
    lin.forward(x, y);
    return test::project(y, w);
  };
  lin.weight.zero_grad();
  lin.bias.zero_grad();
  lin.forward(x, y);
  lin.backward(x, w, &dx);  // d(project)/dy = w
  EXPECT_LT(test::relative_error(dx, test::numeric_gradient(x, loss)), 1e-8);
  EXPECT_LT(test::relative_error(lin.weight.grad, test::numeric_gradient(lin.weight.value, loss)), 1e-8);
  EXPECT_LT(test::relative_error(lin.bias.grad, test::numeric_gradient(lin.bias.value, loss)), 1e-8);
}

TEST(NnLinear, SeededInitIsDeterministicAndBounded) {
  nn::Linear<float> a("a", 64, 8), b("b", 64, 8);
  std::mt19937_64 r1(42), r2(42);
  a.init(r1);
  b.init(r2);
  EXPECT_EQ(a.weight.value, b.weight.value);
  EXPECT_LE(a.weight.value.cwiseAbs().maxCoeff(), 1.0f / 8.0f);
}

TEST(NnActivations, GradientsMatchFiniteDifferences) {
  MatrixD x = test::random_matrix(4, 7, 3), w = test::random_matrix(4, 7, 4), y, dx;
  // Keep ReLU inputs away from its kink so central differences are valid.
  MatrixD xr = x.unaryExpr([](double v) { return std::abs(v) < 1e-3 ? v + 0.01 : v; });
  auto relu_loss = [&] {
    nn::relu_forward(xr, y);
    return test::project(y, w);
  };
  nn::relu_backward(xr, w, dx);
  EXPECT_LT(test::relative_error(dx, test::numeric_gradient(xr, relu_loss)), 1e-8);
  auto gelu_loss = [&] {
    nn::gelu_forward(x, y);
    return test::project(y, w);
  };
  nn::gelu_backward(x, w, dx);
  EXPECT_LT(test::relative_error(dx, test::numeric_gradient(x, gelu_loss)), 1e-8);
  MatrixD one(1, 3), out;
  one << -1, 0, 1;
  nn::gelu_forward(one, out);
  EXPECT_NEAR(out(0, 2), 0.8413447460685429, 1e-12);  // 1·Φ(1)
  EXPECT_NEAR(out(0, 0), -0.15865525393145707, 1e-12);
}

TEST(NnLoss, MaskedMseCountsOnlyTheMaskedRows) {
  MatrixD y = test::random_matrix(5, 3, 5), t = test::random_matrix(5, 3, 6), dy, scratch;
  const std::vector<uint8_t> mask = {1, 0, 1, 1, 0};
  double v = nn::masked_mse_loss(y, t, mask, dy);
  double expect = 0;
  for (int r : {0, 2, 3}) expect += (y.row(r) - t.row(r)).squaredNorm();
  EXPECT_NEAR(v, expect / 9, 1e-15);  // 3 rows of 3
  EXPECT_LT(test::relative_error(dy, test::numeric_gradient(y, [&] { return nn::masked_mse_loss(y, t, mask, scratch); })), 1e-8);
  EXPECT_EQ(dy.row(1).norm() + dy.row(4).norm(), 0.0);
  // All rows counted, it is the plain MSE; none counted, nothing.
  EXPECT_NEAR(nn::masked_mse_loss(y, t, std::vector<uint8_t>(5, 1), dy), nn::mse_loss(y, t, scratch), 1e-15);
  EXPECT_EQ(nn::masked_mse_loss(y, t, std::vector<uint8_t>(5, 0), dy), 0.0);
  EXPECT_EQ(dy.norm(), 0.0);
}

TEST(NnLoss, GradientsMatchFiniteDifferences) {
  MatrixD y = test::random_matrix(5, 3, 5), t = test::random_matrix(5, 3, 6), dy, scratch;
  double v = nn::mse_loss(y, t, dy);
  EXPECT_NEAR(v, (y - t).squaredNorm() / 15, 1e-15);
  EXPECT_LT(test::relative_error(dy, test::numeric_gradient(y, [&] { return nn::mse_loss(y, t, scratch); })), 1e-8);
  nn::l1_loss(y, t, dy);
  EXPECT_LT(test::relative_error(dy, test::numeric_gradient(y, [&] { return nn::l1_loss(y, t, scratch); })), 1e-8);
  nn::Param<double> p("p", 3, 4);
  p.value = test::random_matrix(3, 4, 8);
  double penalty = nn::l1_penalty(p, 0.0006);
  EXPECT_NEAR(penalty, 0.0006 * p.value.cwiseAbs().sum(), 1e-15);
  nn::Param<double> q = p;
  q.zero_grad();
  auto pen = [&] {
    nn::Param<double> tmp = q;
    return nn::l1_penalty(tmp, 0.0006);
  };
  nn::l1_penalty(q, 0.0006);
  EXPECT_LT(test::relative_error(q.grad, test::numeric_gradient(q.value, pen)), 1e-8);
}

TEST(NnAdam, FirstStepAndConvergence) {
  nn::Param<double> p("p", 1, 2);
  p.value << 3, -2;
  nn::Adam<double> adam({.lr = 0.1});
  p.grad << 6, -4;  // gradient of x² + y²
  adam.step({&p});
  // Adam's first step moves each coordinate by lr against the gradient's sign.
  EXPECT_NEAR(p.value(0, 0), 2.9, 1e-6);
  EXPECT_NEAR(p.value(0, 1), -1.9, 1e-6);
  for (int i = 0; i < 500; ++i) {
    p.grad = 2 * p.value;
    adam.step({&p});
  }
  EXPECT_LT(p.value.norm(), 1e-2);
}

TEST(NnAdam, ClippingAndDecoupledDecay) {
  nn::Param<double> p("p", 1, 1);
  p.value << 1;
  p.grad << 100;
  nn::Adam<double> adam({.lr = 0.01, .weight_decay = 0.5, .clip_norm = 1.0});
  EXPECT_NEAR(adam.step({&p}), 100, 1e-12);  // reports the norm before clipping
  // decay: 1 - 0.01·0.5 = 0.995, then the Adam step of 0.01
  EXPECT_NEAR(p.value(0, 0), 0.995 - 0.01, 1e-6);
}
