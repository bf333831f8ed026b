// The pace-scaled latent low-pass (synth/latent_lowpass.h): the trained
// filter bit for bit at a walk, narrower on a run, its adjoint, and a
// synthesized run that keeps more of its acceleration than with one width.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "synth/latent_lowpass.h"

using namespace strider;

namespace {

MatrixF gaussian_rows(int rows, int cols, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g;
  MatrixF x(rows, cols);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = g(rng);
  return x;
}

// (frames, 3) control: forward at `speed` m/s from frame `from` on, walking at 1.2 m/s before.
MatrixF control_at(int frames, int from, double speed) {
  MatrixF c = MatrixF::Zero(frames, 3);
  for (int t = 0; t < frames; ++t) c(t, 1) = float((t < from ? 1.2 : speed) / 60.0);
  return c;
}

// The trained filter written out directly: one σ, taps exp(-k²/2σ²)
// normalized over |k| ≤ ⌈3σ⌉, rows clamped at the ends.
MatrixF reference_lowpass(const MatrixF& x, double sigma) {
  const int r = int(std::ceil(3 * sigma)), n = int(x.rows());
  double sum = 0;
  for (int k = -r; k <= r; ++k) sum += std::exp(-0.5 * k * k / (sigma * sigma));
  MatrixF y = MatrixF::Zero(x.rows(), x.cols());
  for (int t = 0; t < n; ++t)
    for (int k = -r; k <= r; ++k) y.row(t) += float(std::exp(-0.5 * k * k / (sigma * sigma)) / sum) * x.row(std::clamp(t + k, 0, n - 1));
  return y;
}

}  // namespace

TEST(LatentLowpass, AtAWalkIsTheTrainedFilterBitForBit) {
  const MatrixF x = gaussian_rows(90, 5, 1);
  const std::vector<double> sigma = pace_scaled_sigma(control_at(90, 90, 0), 90, 1, 4.0, PaceScaledSigma{});
  for (double s : sigma) ASSERT_EQ(s, 4.0);
  MatrixF fixed, varying, back_fixed, back_varying;
  smooth_time(x, 1, 4.0, fixed);
  smooth_rows(x, sigma, varying);
  EXPECT_EQ(fixed, varying);
  EXPECT_EQ(fixed, reference_lowpass(x, 4.0));
  // Batched: each sequence filtered alone, edges clamped within it.
  MatrixF two(180, 5), both;
  two << x, x.colwise().reverse();
  smooth_time(two, 2, 4.0, both);
  EXPECT_EQ(both.topRows(90), fixed);
  EXPECT_EQ(both.bottomRows(90), reference_lowpass(x.colwise().reverse(), 4.0));
  smooth_time_backward(x, 1, 4.0, back_fixed);
  smooth_rows_backward(x, sigma, back_varying);
  EXPECT_EQ(back_fixed, back_varying);
}

TEST(LatentLowpass, NarrowsInProportionToSpeedAboveAWalkAndNoFurtherThanTheFloor) {
  PaceScaledSigma p;  // 1.6 m/s, floor 0.5
  const std::vector<double> s = pace_scaled_sigma(control_at(40, 10, 2.4), 40, 1, 4.0, p);
  EXPECT_EQ(s[5], 4.0);
  EXPECT_NEAR(s[20], 4.0 * 1.6 / 2.4, 1e-5);
  EXPECT_NEAR(pace_scaled_sigma(control_at(40, 0, 9.0), 40, 1, 4.0, p)[20], 2.0, 1e-12);
  // Per latent step of 4 frames: σ in steps, the mean speed of the step's frames.
  const std::vector<double> strided = pace_scaled_sigma(control_at(40, 0, 3.2), 10, 4, 8.0, p);
  EXPECT_NEAR(strided[3], 8.0 / 4 * 1.6 / 3.2, 1e-5);
  // Off, and a request that is not a number, keep the trained width.
  p.walk_speed = 0;
  EXPECT_EQ(pace_scaled_sigma(control_at(40, 0, 3.2), 40, 1, 4.0, p)[20], 4.0);
  MatrixF nan = control_at(40, 0, 3.2);
  nan(20, 1) = std::nanf("");
  EXPECT_EQ(pace_scaled_sigma(nan, 40, 1, 4.0, PaceScaledSigma{})[20], 4.0);
}

TEST(LatentLowpass, BackwardIsTheAdjointOfForward) {
  // <A x, y> = <x, Aᵀ y> with σ varying from row to row and clamped edges.
  const MatrixF x = gaussian_rows(60, 3, 2), y = gaussian_rows(60, 3, 3);
  std::vector<double> sigma(60);
  for (int t = 0; t < 60; ++t) sigma[size_t(t)] = 1.0 + 3.0 * t / 59.0;
  MatrixF ax, aty;
  smooth_rows(x, sigma, ax);
  smooth_rows_backward(y, sigma, aty);
  const double lhs = double((ax.cast<double>().array() * y.cast<double>().array()).sum());
  const double rhs = double((x.cast<double>().array() * aty.cast<double>().array()).sum());
  EXPECT_NEAR(lhs, rhs, 1e-4 * std::abs(lhs) + 1e-4);
}

TEST(LatentLowpass, ARunKeepsMoreOfItsFastMotion) {
  // A 3 Hz oscillation (a run's steps at 60 fps) through σ₀ = 4 frames and
  // through the pace-scaled width at 3.2 m/s: the narrower filter passes more.
  const int n = 240;
  MatrixF x(n, 1);
  for (int t = 0; t < n; ++t) x(t, 0) = float(std::sin(2 * M_PI * 3.0 * t / 60.0));
  MatrixF fixed, paced;
  smooth_time(x, 1, 4.0, fixed);
  smooth_rows(x, pace_scaled_sigma(control_at(n, 0, 3.2), n, 1, 4.0, PaceScaledSigma{}), paced);
  const double a_fixed = fixed.middleRows(60, 120).cwiseAbs().maxCoeff(), a_paced = paced.middleRows(60, 120).cwiseAbs().maxCoeff();
  // Gaussian gain exp(-(2πfσ)²/2): 0.47 at σ 4 frames, 0.83 at σ 2.
  EXPECT_NEAR(a_fixed, std::exp(-0.5 * std::pow(2 * M_PI * 3.0 / 60.0 * 4.0, 2)), 0.02);
  EXPECT_NEAR(a_paced, std::exp(-0.5 * std::pow(2 * M_PI * 3.0 / 60.0 * 2.0, 2)), 0.02);
}
