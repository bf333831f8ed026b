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

namespace {

// The low-pass over rows [first, first + time) of x into the same rows of y
// (y pre-zeroed), σ_t = sigma_at(t) rows; `adjoint` scatters instead of
// gathering. Taps are recomputed only where σ changes from the row before.
template <class SigmaAt>
void lowpass_block(const MatrixF& x, Eigen::Index first, int time, SigmaAt sigma_at, bool adjoint, MatrixF& y) {
  int r = 0;
  double taps_sigma = std::nan("");
  std::vector<double> w;
  for (int t = 0; t < time; ++t) {
    const double s = sigma_at(t);
    if (!(s == taps_sigma)) w = gaussian_taps(taps_sigma = s, &r);
    for (int k = -r; k <= r; ++k) {
      const Eigen::Index near = first + std::clamp(t + k, 0, time - 1), here = first + t;
      if (adjoint)
        y.row(near) += float(w[size_t(k + r)]) * x.row(here);
      else
        y.row(here) += float(w[size_t(k + r)]) * x.row(near);
    }
  }
}

void smooth_batched(const MatrixF& x, int batch, double sigma, bool adjoint, MatrixF& y) {
  STRIDER_CHECK(batch > 0 && x.rows() % batch == 0, "rows must split into the batch's sequences");
  const int time = int(x.rows()) / batch;
  y = MatrixF::Zero(x.rows(), x.cols());
  for (int b = 0; b < batch; ++b) lowpass_block(x, Eigen::Index(b) * time, time, [sigma](int) { return sigma; }, adjoint, y);
}

void smooth_varying(const MatrixF& x, const std::vector<double>& sigma, bool adjoint, MatrixF& y) {
  STRIDER_CHECK(Eigen::Index(sigma.size()) == x.rows(), "one σ per row");
  y = MatrixF::Zero(x.rows(), x.cols());
  lowpass_block(x, 0, int(x.rows()), [&sigma](int t) { return sigma[size_t(t)]; }, adjoint, y);
}

}  // namespace

void smooth_time(const MatrixF& x, int batch, double sigma, MatrixF& y) { smooth_batched(x, batch, sigma, false, y); }
void smooth_time_backward(const MatrixF& dy, int batch, double sigma, MatrixF& dx) { smooth_batched(dy, batch, sigma, true, dx); }
void smooth_rows(const MatrixF& x, const std::vector<double>& sigma, MatrixF& y) { smooth_varying(x, sigma, false, y); }
void smooth_rows_backward(const MatrixF& dy, const std::vector<double>& sigma, MatrixF& dx) { smooth_varying(dy, sigma, true, dx); }

}  // namespace strider
