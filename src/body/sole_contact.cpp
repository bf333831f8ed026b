#include "body/sole_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>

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
  // The lowest planted vertex jumps where support passes from heel to toe or
  // from one foot to the other; moved by it frame by frame, the body popped
  // by up to 4 cm/frame² (16_15). So the move is smoothed over time within a
  // tube: on planted frames the carrying sole stays within
  // ±kSoleFloatTolerance of the floor (alternating a Gaussian with the
  // projection onto the tube converges to a smooth curve inside it).
  std::vector<bool> planted(size_t(n), false);
  for (int t = 0; t < n && t < int(contacts.size()); ++t) {
    const auto& c = contacts[size_t(t)];
    planted[size_t(t)] = c[0] || c[1] || c[2] || c[3];
  }
  const int reach = int(std::ceil(3 * kSoleShiftSigmaFrames));
  std::vector<double> kernel(size_t(2 * reach + 1));
  for (int d = -reach; d <= reach; ++d) kernel[size_t(d + reach)] = std::exp(-0.5 * d * d / (kSoleShiftSigmaFrames * kSoleShiftSigmaFrames));
  std::vector<double> smooth = e, blurred = e;
  for (int round = 0; round < 40; ++round) {
    for (int t = 0; t < n; ++t) {
      double sum = 0, weight = 0;
      for (int u = std::max(0, t - reach); u <= std::min(n - 1, t + reach); ++u) {
        const double w = kernel[size_t(u - t + reach)];
        sum += w * smooth[size_t(u)], weight += w;
      }
      blurred[size_t(t)] = sum / weight;
      if (planted[size_t(t)])
        blurred[size_t(t)] = std::clamp(blurred[size_t(t)], e[size_t(t)] - kSoleFloatTolerance, e[size_t(t)] + kSoleFloatTolerance);
    }
    smooth.swap(blurred);
  }
  for (int t = 0; t < n; ++t) poses[size_t(t)].translation.y() -= smooth[size_t(t)];
  return smooth;
}

}  // namespace strider
