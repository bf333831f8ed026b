#include "compose/compare.h"

#include <cstdlib>

namespace strider {

CompareResult compare_pictures(const Picture& e, const Picture& a, int threshold, double max_share, double max_mean) {
  CompareResult r;
  r.same_size = e.width == a.width && e.height == a.height;
  if (!r.same_size) return r;
  r.diff = Picture(e.width, e.height);
  size_t failing = 0, n = size_t(e.width) * e.height;
  double sum = 0;
  for (size_t i = 0; i < n; ++i) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      int d = std::abs(int(e.rgb[i * 3 + c]) - int(a.rgb[i * 3 + c]));
      worst = std::max(worst, d);
      sum += d;
    }
    r.max_difference = std::max(r.max_difference, worst);
    bool bad = worst > threshold;
    failing += bad;
    for (int c = 0; c < 3; ++c) r.diff.rgb[i * 3 + c] = uint8_t(e.rgb[i * 3 + c] / 3);
    if (bad) {
      r.diff.rgb[i * 3] = 255;
      r.diff.rgb[i * 3 + 1] = 0;
      r.diff.rgb[i * 3 + 2] = 0;
    }
  }
  r.failing_share = double(failing) / double(n);
  r.mean_difference = sum / double(3 * n);
  r.passed = r.failing_share <= max_share && r.mean_difference <= max_mean;
  return r;
}

}  // namespace strider
