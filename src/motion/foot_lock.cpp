#include "motion/foot_lock.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/math.h"

namespace strider {

namespace {

struct Pull {
  std::vector<double> weight;  // 0: free, 1: at the lock point
  std::vector<Vec3> point;     // lock point (x, z used)
};

// The pull of one foot joint toward its lock points over the clip.
Pull pull_of(const JointMotion& m, int joint, const std::vector<std::array<uint8_t, 4>>& c, int k, int blend, int* runs) {
  const int n = m.frames();
  Pull p{std::vector<double>(size_t(n), 0.0), std::vector<Vec3>(size_t(n), Vec3(0.0))};
  for (int t = 0; t < n;) {
    if (!c[size_t(t)][size_t(k)]) {
      ++t;
      continue;
    }
    int end = t;
    while (end < n && c[size_t(end)][size_t(k)]) ++end;
    // Where it landed. (The run's mean position moves the legs less: MPJPE
    // 14.95 vs 15.17 cm on the test subjects, but skating 49 vs 37 cm/s.)
    const Vec3 lock = m.at(t, joint);
    ++*runs;
    for (int s = std::max(0, t - blend); s < std::min(n, end + blend); ++s) {
      double w = s < t ? smoothstep(double(s - (t - blend)) / blend) : s >= end ? smoothstep(double(end + blend - s) / blend) : 1.0;
      // Where two runs' blends meet, the nearer (stronger) pull wins.
      if (w > p.weight[size_t(s)]) {
        p.weight[size_t(s)] = w;
        p.point[size_t(s)] = lock;
      }
    }
    t = end;
  }
  return p;
}

Vec3 pulled(const Vec3& at, const Pull& p, int t) {
  double w = p.weight[size_t(t)];
  return Vec3(at.x + w * (p.point[size_t(t)].x - at.x), at.y, at.z + w * (p.point[size_t(t)].z - at.z));
}

// Knee position for hip H reaching ankle A with bone lengths a (thigh), b
// (shin), bending toward the original knee K.
Vec3 solve_knee(const Vec3& h, Vec3& a, const Vec3& k, double thigh, double shin) {
  Vec3 d = a - h;
  double dist = glm::length(d);
  const double reach = (thigh + shin) * 0.9999;
  if (dist > reach) {
    a = h + d * (reach / dist);
    d = a - h;
    dist = reach;
  }
  if (dist < 1e-6) return k;
  Vec3 axis = d / dist;
  // Distance along the axis to the knee's foot point, and the knee's offset from it.
  double along = (thigh * thigh - shin * shin + dist * dist) / (2 * dist);
  double off = std::sqrt(std::max(0.0, thigh * thigh - along * along));
  Vec3 bend = (k - h) - axis * glm::dot(k - h, axis);
  double bl = glm::length(bend);
  if (bl < 1e-9) return h + axis * along;
  return h + axis * along + bend * (off / bl);
}

}  // namespace

FootLockReport lock_feet(JointMotion& m, const std::vector<std::array<uint8_t, 4>>& contacts, const FootLockOptions& o) {
  if (int(contacts.size()) != m.frames()) fail(Where{m.source, 0, "contacts"}, "contact frames do not match the motion");
  FootLockReport r;
  const int blend = std::max(o.blend, 1);
  for (int side = 0; side < 2; ++side) {
    const int hip = side ? 5 : 1, knee = hip + 1, heel = hip + 2, toe = hip + 3;
    Pull ph = pull_of(m, heel, contacts, side * 2, blend, &r.runs), pt = pull_of(m, toe, contacts, side * 2 + 1, blend, &r.runs);
    for (int t = 0; t < m.frames(); ++t) {
      const double wh = ph.weight[size_t(t)], wt = pt.weight[size_t(t)];
      if (wh == 0 && wt == 0) continue;
      const Vec3 H = m.at(t, hip), K = m.at(t, knee), A = m.at(t, heel), T = m.at(t, toe);
      const double thigh = glm::length(K - H), shin = glm::length(A - K), foot = glm::length(T - A);
      Vec3 a = A, tt = T;
      if (wh > 0 && wt > 0) {
        a = pulled(A, ph, t);
        tt = pulled(T, pt, t);
        Vec3 f = tt - a;
        if (glm::length(f) > 1e-9) tt = a + f * (foot / glm::length(f));
      } else if (wh > 0) {
        a = pulled(A, ph, t);
        tt = T + (a - A);
      } else {
        tt = pulled(T, pt, t);
        a = A + (tt - T);
      }
      Vec3 reached = a;
      Vec3 k = solve_knee(H, reached, K, thigh, shin);
      tt += reached - a;  // a target out of reach pulls the toe back with the heel
      r.max_shift_m = std::max({r.max_shift_m, double(glm::length(reached - A)), double(glm::length(tt - T))});
      m.at(t, knee) = k;
      m.at(t, heel) = reached;
      m.at(t, toe) = tt;
    }
  }
  return r;
}

}  // namespace strider
