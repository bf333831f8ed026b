#include "body/sole_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Sparse>

#include "motion/contacts.h"

namespace strider {

SoleVertices sole_vertices(const BodyModel& body) {
  SoleVertices s;
  for (int v = 0; v < body.vertices(); ++v) {
    Eigen::Index j = 0;
    body.weights.row(v).maxCoeff(&j);
    if (j == kLAnkleS || j == kLFoot) s.left.push_back(v);
    if (j == kRAnkleS || j == kRFoot) s.right.push_back(v);
  }
  return s;
}

std::array<double, 2> lowest_sole(const PosedBody& posed, const SoleVertices& soles) {
  std::array<double, 2> low = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  for (int v : soles.left) low[0] = std::min(low[0], posed.vertices(v, 1));
  for (int v : soles.right) low[1] = std::min(low[1], posed.vertices(v, 1));
  return low;
}

std::vector<double> rest_soles_on_floor(const BodyModel& body, const BodyShape& shape, const JointMotion& motion,
                                        std::vector<BodyPose>& poses) {
  const int n = int(poses.size());
  const SoleVertices soles = sole_vertices(body);
  const auto contacts = detect_contacts(motion);
  const double none = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> e(size_t(n), none);
  PosedBody posed;
  for (int t = 0; t < n && t < int(contacts.size()); ++t) {
    const auto& c = contacts[size_t(t)];
    bool left = c[0] || c[1], right = c[2] || c[3];
    if (!left && !right) continue;
    // A foot flat on the floor (heel and toe) carries the body: the other,
    // pivoting on its toe joint, pitches its mesh's tip below the floor, and
    // following that tip sank the body 2–4 cm at every push-off (16_15).
    const bool left_flat = c[0] && c[1], right_flat = c[2] && c[3];
    if (left_flat != right_flat) left = left_flat, right = right_flat;
    pose_body(body, shape, poses[size_t(t)], posed);
    const std::array<double, 2> low = lowest_sole(posed, soles);
    e[size_t(t)] =
        std::min(left ? low[0] : std::numeric_limits<double>::infinity(), right ? low[1] : std::numeric_limits<double>::infinity());
    if (!std::isfinite(e[size_t(t)])) e[size_t(t)] = none;  // a body without foot vertices
  }
  int prev = -1;
  for (int t = 0; t <= n; ++t) {
    if (t < n && std::isnan(e[size_t(t)])) continue;
    for (int u = prev + 1; u < t; ++u) {
      if (prev < 0 && t == n)
        e[size_t(u)] = 0;  // no planted frame at all
      else if (prev < 0)
        e[size_t(u)] = e[size_t(t)];
      else if (t == n)
        e[size_t(u)] = e[size_t(prev)];
      else
        e[size_t(u)] = e[size_t(prev)] + (e[size_t(t)] - e[size_t(prev)]) * double(u - prev) / double(t - prev);
    }
    prev = t;
  }
  // The lowest planted vertex jumps where support passes from foot to foot
  // (and a decoder's hovering feet make it jump more); moved by it frame by
  // frame, the body popped by up to 4 cm/frame² (16_15). So the move s is
  // the least-squares trade of the two:
  //   min Σ_planted (s_t − e_t)² + λ Σ_t (s_{t−1} − 2 s_t + s_{t+1})²
  // (frames in the air follow the interpolated e with a weight of 1e-6),
  // a pentadiagonal system solved once. λ = 3 was chosen on
  // the test clips' capture: the carrying sole within 5 mm of the floor on
  // 96.9 % of planted frames (worst 11 mm) and the root's vertical
  // acceleration at the capture's (λ 10: 93.3 %, 30: 86.2 %).
  const double lambda = kSoleSmoothing;
  if (n < 3) {
    for (int t = 0; t < n; ++t) poses[size_t(t)].translation.y() -= e[size_t(t)];
    return e;
  }
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd rhs(n);
  for (int t = 0; t < n; ++t) {
    const auto& c = t < int(contacts.size()) ? contacts[size_t(t)] : std::array<uint8_t, 4>{};
    const double w = c[0] || c[1] || c[2] || c[3] ? 1.0 : 1e-6;
    entries.push_back({t, t, w});
    rhs[t] = w * e[size_t(t)];
  }
  for (int t = 1; t + 1 < n; ++t) {
    const int idx[3] = {t - 1, t, t + 1};
    const double d[3] = {1, -2, 1};
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) entries.push_back({idx[i], idx[k], lambda * d[i] * d[k]});
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  const Eigen::VectorXd solved = solver.solve(rhs);
  std::vector<double> smooth(e.size());
  for (int t = 0; t < n; ++t) smooth[size_t(t)] = solver.info() == Eigen::Success ? solved[t] : e[size_t(t)];
  for (int t = 0; t < n; ++t) poses[size_t(t)].translation.y() -= smooth[size_t(t)];
  return smooth;
}

}  // namespace strider
