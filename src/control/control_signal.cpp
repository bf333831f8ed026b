#include "control/control_signal.h"

#include <cmath>
#include <cstdio>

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

std::vector<std::string> range_warnings(const ControlSignal& s, const ControlRange& r, const std::string& file,
                                        const std::string& source) {
  struct Channel {
    const char* key;
    const char* unit;
    double ControlFrame::*field;
  };
  const Channel channels[3] = {{"forward", "m/s", &ControlFrame::forward},
                               {"sideways", "m/s", &ControlFrame::sideways},
                               {"turn", "deg/s", &ControlFrame::turn}};
  std::vector<std::string> out;
  for (const ControlPart& p : s.parts)
    for (const Channel& c : channels) {
      double lo = r.lo.*c.field, hi = r.hi.*c.field, worst = 0;
      bool outside = false;
      for (int i = p.first; i < p.first + p.count && i < s.size(); ++i) {
        double v = s.frames[size_t(i)].*c.field;
        if (v < lo || v > hi) {
          if (!outside || std::abs(v) > std::abs(worst)) worst = v;
          outside = true;
        }
      }
      if (!outside) continue;
      char buf[384];
      std::snprintf(buf, sizeof buf, "%s:%d: %s.%s: reaches %.2f %s, beyond the trained range %.2f..%.2f %s (%s)",
                    file.c_str(), p.line, p.label.c_str(), c.key, worst, c.unit, lo, hi, c.unit, source.c_str());
      out.push_back(buf);
    }
  return out;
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
