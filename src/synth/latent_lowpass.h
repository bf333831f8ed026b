// The mapper's latent low-pass with its width following the gait's pace.
//
// The mapper was trained with one Gaussian of σ = latent_sigma frames on its
// output (control_mapper.h): about right for walking, whose steps come at
// ~2 Hz. A run's steps come at ~3 Hz with sharper foot strikes, and the same
// σ takes a third of its acceleration away (docs/synthesis.md, "Runs that
// move like runs"). So in synthesis σ shrinks in proportion to the requested
// speed above a walk:
//   σ(t) = σ₀ · clamp(v_walk / |v(t)|, min_ratio, 1)
// with |v(t)| the requested ground speed (control [66:68], m/s). At a walk
// the filter is the trained one, bit for bit.
//
// smooth_rows: y_t = Σ_k w_t(k) · x_clamp(t+k), w_t the normalized Gaussian
// taps of σ_t (radius ⌈3σ_t⌉, edges clamped), as smooth_time with one σ.
// smooth_rows_backward is its adjoint: dx_clamp(t+k) += w_t(k) · dy_t.
#pragma once
#include <vector>

#include "nn/tensor.h"

namespace strider {

using MatrixF = nn::Matrix<float>;

// Normalized Gaussian taps w[k + r], k in [-r, r], r = ⌈3σ⌉.
std::vector<double> gaussian_taps(double sigma, int* radius);

struct PaceScaledSigma {
  double walk_speed = 1.6;  // m/s at and below which σ is the trained σ₀ (0: off, σ₀ everywhere)
  double min_ratio = 0.5;   // σ never falls below min_ratio · σ₀
};

// σ per latent step (in steps) for `control` (frames, 3: m/frame, m/frame,
// rad/frame at 60 fps), σ₀ in frames, `stride` frames per latent step; each
// step takes the mean speed of its frames. Rows past the control repeat its
// last frame, as synthesis pads.
std::vector<double> pace_scaled_sigma(const MatrixF& control, int steps, int stride, double sigma0, const PaceScaledSigma& p);

// Gaussian low-pass down the rows of each of `batch` sequences (edges
// clamped) and its adjoint; sigma in rows.
void smooth_time(const MatrixF& x, int batch, double sigma, MatrixF& y);
void smooth_time_backward(const MatrixF& dy, int batch, double sigma, MatrixF& dx);

// Low-pass down the rows of x (one sequence) with σ_t rows at row t.
void smooth_rows(const MatrixF& x, const std::vector<double>& sigma, MatrixF& y);
void smooth_rows_backward(const MatrixF& dy, const std::vector<double>& sigma, MatrixF& dx);

}  // namespace strider
