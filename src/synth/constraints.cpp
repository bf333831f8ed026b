#include "synth/constraints.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "core/math.h"
#include "synth/latent_lowpass.h"

namespace strider {
namespace {

constexpr double kFacingSigma = 20;  // frames, as compute_features smooths the facing
constexpr int kFeet[4] = {kLAnkle, kLToe, kRAnkle, kRToe};
constexpr double kLowFootCm = 5;  // DESIGN.md's skating gate
constexpr double kHoverCm = 10;   // lift: above planted height + this, a foot is in the air

Vec3 local_cm(const MatrixF& s, int t, int j) { return Vec3(s(t, 3 + 3 * j), s(t, 4 + 3 * j), s(t, 5 + 3 * j)) * kCm; }
void add_grad(MatrixF& g, int t, int j, const Vec3& d_cm) {
  // d cost / d raw metres = d cost / d cm · 100
  g(t, 3 + 3 * j) += float(d_cm.x * kCm);
  g(t, 4 + 3 * j) += float(d_cm.y * kCm);
  g(t, 5 + 3 * j) += float(d_cm.z * kCm);
}

}  // namespace

bool set_constraint_weight(ConstraintWeights& w, const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos) return false;
  const std::string name = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0' || !std::isfinite(v) || v < 0) return false;
  for (const ConstraintTermInfo& t : kConstraintTerms)
    if (name == t.name) {
      w.*t.weight = v;
      return true;
    }
  return false;
}

ConstraintTargets constraint_targets(const MatrixF& control, const Contacts& contacts, const std::array<float, 3>& std) {
  ConstraintTargets t;
  Features f;
  f.values.assign(size_t(control.rows()) * kFeatures, 0.0);
  for (Eigen::Index r = 0; r < control.rows(); ++r)
    for (int k = 0; k < 3; ++k) f.row(int(r))[kFeatVelX + k] = control(r, k);
  t.root = integrate_root(f);
  t.contacts = contacts;
  t.control = control;
  t.control_std = std;
  return t;
}

std::array<double, kJoints> median_bone_lengths(const MatrixF& seq) {
  std::array<double, kJoints> out{};
  std::vector<double> v(size_t(seq.rows()));
  for (int j = 1; j < kJoints; ++j) {
    for (Eigen::Index t = 0; t < seq.rows(); ++t)
      v[size_t(t)] = glm::length(local_cm(seq, int(t), j) - local_cm(seq, int(t), kParents[size_t(j)]));
    if (v.empty()) continue;
    std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
    out[size_t(j)] = v[v.size() / 2];
  }
  return out;
}

ConstraintTerms constraint_cost(const MatrixF& s, const ConstraintTargets& tg, const ConstraintWeights& w, MatrixF* grad) {
  const int n = int(s.rows());
  ConstraintTerms c;
  if (grad) *grad = MatrixF::Zero(s.rows(), s.cols());
  if (n == 0) return c;
  std::vector<Quat> rot{size_t(n)};
  for (int t = 0; t < n; ++t) rot[size_t(t)] = yaw_rotation(tg.root[size_t(t)].heading);
  auto world = [&](int t, int j) { return rot[size_t(t)] * local_cm(s, t, j) + tg.root[size_t(t)].position * kCm; };

  // skate: planted = in contact at t and t + 1, or below kLowFoot at both
  // (a foot that low is on the floor whatever the square waves say)
  auto low = [&](int t, int i) { return local_cm(s, t, kFeet[i]).y < kLowFootCm; };
  auto is_planted = [&](int t, int i) {
    return (tg.contacts[size_t(t)][size_t(i)] && tg.contacts[size_t(t) + 1][size_t(i)]) || (low(t, i) && low(t + 1, i));
  };
  long planted = 0;
  for (int t = 0; t + 1 < n; ++t)
    for (int i = 0; i < 4; ++i) planted += is_planted(t, i);
  if (planted) {
    for (int t = 0; t + 1 < n; ++t)
      for (int i = 0; i < 4; ++i) {
        if (!is_planted(t, i)) continue;
        Vec3 v = world(t + 1, kFeet[i]) - world(t, kFeet[i]);
        c.skate += glm::dot(v, v) / double(planted);
        if (grad) {
          Vec3 d = v * (2 * w.skate / double(planted));
          add_grad(*grad, t + 1, kFeet[i], glm::inverse(rot[size_t(t) + 1]) * d);
          add_grad(*grad, t, kFeet[i], -(glm::inverse(rot[size_t(t)]) * d));
        }
      }
  }
  // lift and clearance: mean e² over the trusted foot frames whose square
  // wave is `contact`, where e = sign · (y − target_i) > 0 is how far the
  // foot's height misses (d e/d y = sign). Past `cap` the cost stops growing
  // and stops pulling.
  auto height_term = [&](bool contact, double sign, const std::array<double, 4>& target, double cap, double weight, double& term) {
    auto counts = [&](int t, int i) {
      return bool(tg.contacts[size_t(t)][size_t(i)]) == contact && (tg.trusted.empty() || tg.trusted[size_t(t)]);
    };
    long count = 0;
    for (int t = 0; t < n; ++t)
      for (int i = 0; i < 4; ++i) count += counts(t, i);
    if (!count) return;
    for (int t = 0; t < n; ++t)
      for (int i = 0; i < 4; ++i) {
        if (!counts(t, i)) continue;
        double e = sign * (local_cm(s, t, kFeet[i]).y - target[size_t(i)]);
        if (e <= 0) continue;
        const bool capped = e > cap;
        e = std::min(e, cap);
        term += e * e / double(count);
        if (grad && !capped) add_grad(*grad, t, kFeet[i], Vec3(0, 2 * weight * e * sign / double(count), 0));
      }
  };
  // lift: planted feet on the floor. A foot far above its planted height is
  // in the air whatever the square waves say (FootstepNet's contacts are
  // wrong there, and under absurd requests often).
  height_term(true, 1, kPlantedFootCm, kHoverCm, w.lift, c.lift);
  // clearance: a foot the square waves have in the air clears the floor
  const double clear = kSwingClearanceCm;
  height_term(false, -1, {clear, clear, clear, clear}, std::numeric_limits<double>::infinity(), w.clearance, c.clearance);
  // ground, hips, root, bones: per frame
  const double per_foot = 1.0 / (4.0 * n), per_frame = 1.0 / n, per_bone = 1.0 / (double(kJoints - 1) * n);
  for (int t = 0; t < n; ++t) {
    for (int i = 0; i < 4; ++i) {
      double y = local_cm(s, t, kFeet[i]).y;
      if (y >= 0) continue;
      c.ground += y * y * per_foot;
      if (grad) add_grad(*grad, t, kFeet[i], Vec3(0, 2 * w.ground * y * per_foot, 0));
    }
    Vec3 h = local_cm(s, t, kHips);
    c.hips += (h.x * h.x + h.z * h.z) * per_frame;
    if (grad) add_grad(*grad, t, kHips, Vec3(2 * w.hips * h.x * per_frame, 0, 2 * w.hips * h.z * per_frame));
    if (t + 1 < n) {
      // The offset's change per frame is what the root's velocity sees.
      Vec3 d = local_cm(s, t + 1, kHips) - h;
      c.hips_velocity += (d.x * d.x + d.z * d.z) * per_frame;
      if (grad) {
        Vec3 g(2 * w.hips_velocity * d.x * per_frame, 0, 2 * w.hips_velocity * d.z * per_frame);
        add_grad(*grad, t + 1, kHips, g);
        add_grad(*grad, t, kHips, -g);
      }
    }
    for (int k = 0; k < 3; ++k) {
      double e = (double(s(t, kFeatVelX + k)) - double(tg.control(t, k))) / tg.control_std[size_t(k)];
      c.root += e * e * per_frame;
      if (grad) (*grad)(t, kFeatVelX + k) += float(2 * w.root * e * per_frame / tg.control_std[size_t(k)]);
    }
    for (int j = 1; j < kJoints; ++j) {
      const int p = kParents[size_t(j)];
      Vec3 b = local_cm(s, t, j) - local_cm(s, t, p);
      double len = glm::length(b), e = len - tg.bone_cm[size_t(j)];
      c.bones += e * e * per_bone;
      if (grad && len > 1e-9) {
        Vec3 d = b * (2 * w.bones * e * per_bone / len);
        add_grad(*grad, t, j, d);
        add_grad(*grad, t, p, -d);
      }
    }
  }
  // facing: s = G * sin φ, sin φ = a_z / |a_xz|
  MatrixF phi(n, 1), smooth, dphi;
  std::vector<Vec3> across{size_t(n)};
  for (int t = 0; t < n; ++t) {
    Vec3 a = local_cm(s, t, kLShoulder) - local_cm(s, t, kRShoulder) + local_cm(s, t, kLHip) - local_cm(s, t, kRHip);
    across[size_t(t)] = a;
    double r = std::hypot(a.x, a.z);
    phi(t, 0) = r > 1e-9 ? float(a.z / r) : 0.f;
  }
  smooth_time(phi, 1, kFacingSigma, smooth);
  for (int t = 0; t < n; ++t) c.facing += double(smooth(t, 0)) * smooth(t, 0) * per_frame;
  if (grad) {
    MatrixF ds(n, 1);
    for (int t = 0; t < n; ++t) ds(t, 0) = float(2 * w.facing * smooth(t, 0) * per_frame);
    smooth_time_backward(ds, 1, kFacingSigma, dphi);
    for (int t = 0; t < n; ++t) {
      Vec3 a = across[size_t(t)];
      double r2 = a.x * a.x + a.z * a.z, r = std::sqrt(r2);
      if (r < 1e-9) continue;
      // d(a_z / r)/da_x = −a_x a_z / r³, d/da_z = a_x² / r³
      Vec3 d(-a.x * a.z / (r2 * r) * dphi(t, 0), 0, a.x * a.x / (r2 * r) * dphi(t, 0));
      add_grad(*grad, t, kLShoulder, d);
      add_grad(*grad, t, kRShoulder, -d);
      add_grad(*grad, t, kLHip, d);
      add_grad(*grad, t, kRHip, -d);
    }
  }
  return c;
}

}  // namespace strider
