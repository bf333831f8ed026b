#include "control/control_signal.h"

#include <cmath>

namespace strider {

namespace {
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
}

std::array<double, 3> to_feature_units(const ControlFrame& c, double fps) {
  return {c.sideways / fps, c.forward / fps, c.turn * kDegToRad / fps};
}

ControlFrame from_feature_units(double vx, double vz, double yaw, double fps) {
  return {vx * fps, vz * fps, yaw * fps / kDegToRad};
}

std::vector<std::array<double, 2>> integrate_path(const ControlSignal& s) {
  std::vector<std::array<double, 2>> path;
  path.reserve(s.frames.size());
  double x = s.start_x, z = s.start_z, h = s.start_heading;
  for (const ControlFrame& c : s.frames) {
    path.push_back({x, z});
    auto [vx, vz, yaw] = to_feature_units(c, s.fps);
    h += yaw;
    // Local x is left, z forward; heading h = atan2(x, z) of the forward axis.
    double fx = std::sin(h), fz = std::cos(h), lx = std::cos(h), lz = -std::sin(h);
    x += vz * fx + vx * lx;
    z += vz * fz + vx * lz;
  }
  return path;
}

}  // namespace strider
