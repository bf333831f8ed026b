#include "synth/time_reversal.h"

#include <algorithm>

namespace strider {

Features time_reversed(const Features& features) {
  JointMotion world = integrate_features(features);
  const int frames = world.frames();
  JointMotion reversed = world;
  for (int f = 0; f < frames; ++f)
    for (int j = 0; j < kJoints; ++j) reversed.at(f, j) = world.at(frames - 1 - f, j);
  return compute_features(reversed);
}

double median_forward_speed(const Features& features) {
  std::vector<double> speed;
  for (int f = 0; f < features.frames(); ++f) speed.push_back(features.row(f)[kFeatVelZ] * features.fps);
  if (speed.empty()) return 0;
  auto mid = speed.begin() + std::ptrdiff_t(speed.size() / 2);
  std::nth_element(speed.begin(), mid, speed.end());
  return *mid;
}

std::vector<DatasetClip> reversed_walks(const std::vector<DatasetClip>& clips) {
  std::vector<DatasetClip> out;
  for (const DatasetClip& c : clips) {
    const double v = median_forward_speed(c.features);
    if (c.features.frames() < 2 || v < kWalkMinSpeed || v > kWalkMaxSpeed) continue;
    out.push_back({c.name + "~reversed", c.subject, c.path, time_reversed(c.features)});
  }
  return out;
}

}  // namespace strider
