#include "motion/contacts.h"

#include <algorithm>

namespace strider {

std::vector<std::array<uint8_t, 4>> detect_contacts(const JointMotion& m, const ContactParams& p) {
  int n = m.frames();
  std::vector<std::array<uint8_t, 4>> raw(static_cast<size_t>(n)), out(static_cast<size_t>(n));
  for (int f = 0; f < n; ++f) {
    int a = std::max(f - 1, 0), b = std::min(f + 1, n - 1);
    double dt = (b - a) / m.fps;
    for (int k = 0; k < 4; ++k) {
      int j = kFootJoints[k];
      bool heel = (k % 2) == 0;
      double speed = dt > 0 ? glm::length(m.at(b, j) - m.at(a, j)) / dt : 0;
      double h = m.at(f, j).y;
      raw[f][k] = (h < (heel ? p.heel_height : p.toe_height) && speed < p.max_speed) ? 1 : 0;
    }
  }
  int half = std::max(p.filter, 1) / 2;
  for (int f = 0; f < n; ++f) {
    for (int k = 0; k < 4; ++k) {
      int on = 0, count = 0;
      for (int g = std::max(f - half, 0); g <= std::min(f + half, n - 1); ++g) {
        on += raw[g][k];
        ++count;
      }
      out[f][k] = (2 * on > count) ? 1 : 0;
    }
  }
  return out;
}

}  // namespace strider
