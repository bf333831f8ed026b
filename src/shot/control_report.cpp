#include "shot/control_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "compose/plot.h"

namespace strider {

Picture control_plot(const ControlSignal& s, const std::string& title) {
  Series fwd{"forward", {}, {40, 110, 200}}, side{"sideways (left +)", {}, {214, 96, 40}}, turn{"turn (left +)", {}, {60, 160, 80}};
  for (const ControlFrame& c : s.frames) {
    fwd.y.push_back(c.forward);
    side.y.push_back(c.sideways);
    turn.y.push_back(c.turn);
  }
  LinePlotSpec speed;
  speed.title = title + ": speed";
  speed.x_label = "time (s)";
  speed.y_label = "m/s";
  speed.x_scale = 1 / s.fps;
  speed.height = 300;
  LinePlotSpec rate = speed;
  rate.title = title + ": turn rate";
  rate.y_label = "deg/s";
  Picture signals = stack_vertically({line_plot({fwd, side}, speed), line_plot({turn}, rate)});
  Picture path = path_plot({{"root path", integrate_path(s), {30, 30, 30}}}, "ground path (dot: start)", signals.height);
  Picture out(signals.width + path.width, std::max(signals.height, path.height), 255);
  paste(out, signals, 0, 0);
  paste(out, path, signals.width, 0);
  return out;
}

std::string control_csv(const ControlSignal& s) {
  std::string csv = "time_s,sideways_m_s,forward_m_s,turn_deg_s,x_m,z_m\n";
  auto path = integrate_path(s);
  char buf[160];
  for (int i = 0; i < s.size(); ++i) {
    const ControlFrame& c = s.frames[size_t(i)];
    std::snprintf(buf, sizeof buf, "%.4f,%.5f,%.5f,%.4f,%.4f,%.4f\n", i / s.fps, c.sideways, c.forward, c.turn, path[size_t(i)][0],
                  path[size_t(i)][1]);
    csv += buf;
  }
  return csv;
}

std::string control_summary(const ControlSignal& s) {
  auto range = [&](auto get) {
    double lo = INFINITY, hi = -INFINITY;
    for (const ControlFrame& c : s.frames) lo = std::min(lo, get(c)), hi = std::max(hi, get(c));
    return std::make_pair(lo, hi);
  };
  auto f = range([](const ControlFrame& c) { return c.forward; });
  auto sw = range([](const ControlFrame& c) { return c.sideways; });
  auto t = range([](const ControlFrame& c) { return c.turn; });
  auto path = integrate_path(s);
  double length = 0;
  for (size_t i = 1; i < path.size(); ++i) length += std::hypot(path[i][0] - path[i - 1][0], path[i][1] - path[i - 1][1]);
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "%.2f s, %d frames at %.0f fps; forward %.2f..%.2f m/s, sideways %.2f..%.2f m/s, turn %.1f..%.1f deg/s; "
                "path %.2f m",
                s.seconds(), s.size(), s.fps, f.first, f.second, sw.first, sw.second, t.first, t.second, length);
  return buf;
}

}  // namespace strider
