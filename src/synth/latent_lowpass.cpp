#include "synth/latent_lowpass.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"

namespace strider {

std::vector<double> gaussian_taps(double sigma, int* radius) {
  *radius = int(std::ceil(3 * sigma));
  std::vector<double> w(size_t(2 * *radius + 1));
  double sum = 0;
  for (int k = -*radius; k <= *radius; ++k) sum += w[size_t(k + *radius)] = std::exp(-0.5 * k * k / (sigma * sigma));
  for (double& v : w) v /= sum;
  return w;
}

std::vector<double> pace_scaled_sigma(const MatrixF& control, int steps, int stride, double sigma0, const PaceScaledSigma& p) {
  STRIDER_CHECK(control.rows() > 0 && control.cols() == 3 && stride > 0, "control rows are (sideways, forward, turn)");
  std::vector<double> sigma(size_t(steps), sigma0 / stride);
  if (!(p.walk_speed > 0) || !(sigma0 > 0)) return sigma;
  const Eigen::Index last = control.rows() - 1;
  for (int s = 0; s < steps; ++s) {
    double speed = 0;
    for (int f = 0; f < stride; ++f) {
      const Eigen::Index t = std::min<Eigen::Index>(Eigen::Index(s) * stride + f, last);
      speed += std::hypot(double(control(t, 0)), double(control(t, 1))) * 60.0 / stride;  // m/frame at 60 fps → m/s
    }
    // A non-finite request keeps σ₀ (the mapper saturates it anyway).
    if (std::isfinite(speed) && speed > p.walk_speed) sigma[size_t(s)] *= std::max(p.min_ratio, p.walk_speed / speed);
  }
  return sigma;
}

void smooth_rows(const MatrixF& x, const std::vector<double>& sigma, MatrixF& y) {
  STRIDER_CHECK(Eigen::Index(sigma.size()) == x.rows(), "one σ per row");
  const int time = int(x.rows());
  y = MatrixF::Zero(x.rows(), x.cols());
  for (int t = 0; t < time; ++t) {
    int r = 0;
    const std::vector<double> w = gaussian_taps(sigma[size_t(t)], &r);
    for (int k = -r; k <= r; ++k) y.row(t) += float(w[size_t(k + r)]) * x.row(std::clamp(t + k, 0, time - 1));
  }
}

void smooth_rows_backward(const MatrixF& dy, const std::vector<double>& sigma, MatrixF& dx) {
  STRIDER_CHECK(Eigen::Index(sigma.size()) == dy.rows(), "one σ per row");
  const int time = int(dy.rows());
  dx = MatrixF::Zero(dy.rows(), dy.cols());
  for (int t = 0; t < time; ++t) {
    int r = 0;
    const std::vector<double> w = gaussian_taps(sigma[size_t(t)], &r);
    for (int k = -r; k <= r; ++k) dx.row(std::clamp(t + k, 0, time - 1)) += float(w[size_t(k + r)]) * dy.row(t);
  }
}

}  // namespace strider
