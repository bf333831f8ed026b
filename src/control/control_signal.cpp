#include "control/control_signal.h"

#include <cmath>
#include <cstdio>

namespace strider {

namespace {
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
}

bool replays_capture(const ControlSignal& signal) {
  for (const ControlPart& p : signal.parts)
    if (p.replayed) return true;
  return false;
}

std::array<double, 3> to_feature_units(const ControlFrame& c, double fps) {
  return {c.sideways / fps, c.forward / fps, c.turn * kDegToRad / fps};
}

ControlFrame from_feature_units(double vx, double vz, double yaw, double fps) { return {vx * fps, vz * fps, yaw * fps / kDegToRad}; }

std::vector<std::string> range_warnings(const ControlSignal& s, const ControlRange& r, const std::string& file, const std::string& source) {
  struct Channel {
    const char* key;
    const char* unit;
    double ControlFrame::*field;
    int ControlPart::*line;
  };
  const Channel channels[3] = {{"forward", "m/s", &ControlFrame::forward, &ControlPart::forward_line},
                               {"sideways", "m/s", &ControlFrame::sideways, &ControlPart::sideways_line},
                               {"turn", "deg/s", &ControlFrame::turn, &ControlPart::turn_line}};
  auto part_of = [&](int frame) {
    for (size_t k = 0; k < s.parts.size(); ++k)
      if (frame >= s.parts[k].first && frame < s.parts[k].first + s.parts[k].count) return int(k);
    return -1;
  };
  // worst[part][channel]: the most extreme value of the runs blamed on it.
  std::vector<std::array<double, 3>> worst(s.parts.size(), {0, 0, 0});
  std::vector<std::array<bool, 3>> blamed(s.parts.size(), {false, false, false});
  for (int c = 0; c < 3; ++c) {
    const double lo = r.lo.*channels[c].field, hi = r.hi.*channels[c].field;
    auto beyond = [&](double v) { return v > hi ? v - hi : v < lo ? lo - v : 0.0; };
    for (int i = 0; i < s.size();) {
      if (beyond(s.frames[size_t(i)].*channels[c].field) <= 0) {
        ++i;
        continue;
      }
      int peak = i;
      for (; i < s.size() && beyond(s.frames[size_t(i)].*channels[c].field) > 0; ++i)
        if (beyond(s.frames[size_t(i)].*channels[c].field) > beyond(s.frames[size_t(peak)].*channels[c].field)) peak = i;
      const int k = part_of(peak);
      if (k < 0) continue;
      const double v = s.frames[size_t(peak)].*channels[c].field;
      if (!blamed[size_t(k)][size_t(c)] || beyond(v) > beyond(worst[size_t(k)][size_t(c)])) worst[size_t(k)][size_t(c)] = v;
      blamed[size_t(k)][size_t(c)] = true;
    }
  }
  std::vector<std::string> out;
  for (size_t k = 0; k < s.parts.size(); ++k)
    for (int c = 0; c < 3; ++c) {
      if (!blamed[k][size_t(c)]) continue;
      const ControlPart& p = s.parts[k];
      const Channel& ch = channels[c];
      const int line = p.*ch.line > 0 ? p.*ch.line : p.line;
      char buf[384];
      std::snprintf(buf, sizeof buf, "%s:%d: %s.%s: reaches %.2f %s, beyond the trained range %.2f..%.2f %s (%s)", file.c_str(), line,
                    p.label.c_str(), ch.key, worst[k][size_t(c)], ch.unit, r.lo.*ch.field, r.hi.*ch.field, ch.unit, source.c_str());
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
