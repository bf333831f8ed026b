#include "control/script.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/error.h"
#include "core/files.h"
#include "core/log.h"
#include "core/math.h"
#include "core/option_label.h"
#include "core/text.h"
#include "core/toml_fields.h"

namespace strider {

namespace {

constexpr double kFps = 60;
constexpr double kPi = 3.14159265358979323846;

struct Ctx : TomlFields {
  ControlScriptInfo* info = nullptr;
};

// Like TomlFields::check_keys, for a fixed list plus extra keys (a host file's).
void check_keys(const Ctx& c, const toml::table& t, const std::string& part, std::initializer_list<const char*> allowed,
                const std::vector<std::string>& also = {}) {
  std::vector<std::string> keys(allowed.begin(), allowed.end());
  keys.insert(keys.end(), also.begin(), also.end());
  c.check_keys(t, part, keys);
}

double number(const Ctx& c, const toml::table& t, const std::string& part, const char* key, double fallback, double lo = -1e9,
              double hi = 1e9) {
  return c.number(t, part, key, fallback, lo, hi);
}

double required(const Ctx& c, const toml::table& t, const toml::node& where, const std::string& part, const char* key, double lo,
                double hi) {
  if (!t.get(key)) c.error(where, part + "." + key, "missing (required)");
  return number(c, t, part, key, 0, lo, hi);
}

std::string text(const Ctx& c, const toml::table& t, const toml::node& where, const std::string& part, const char* key) {
  const toml::node* n = t.get(key);
  if (!n) c.error(where, part + "." + key, "missing (required)");
  auto s = n->value_exact<std::string>();
  if (!s || s->empty()) c.error(*n, part + "." + key, "expected a non-empty string");
  return *s;
}

double g_max_seconds = kDefaultMaxControlSeconds;

// A part's frames; a script longer than the limit fails at that part before
// a frame is made (a trace ending at t = 1e9 s would fill the memory).
void push_seconds(const Ctx& c, const toml::node& where, const std::string& part, ControlSignal& s, double seconds,
                  const std::function<ControlFrame(double)>& at) {
  if (!(s.seconds() + seconds <= g_max_seconds + 1e-9))
    c.error(where, part,
            "the control reaches " + format_number(s.seconds() + seconds, s.seconds() + seconds < 1e9 ? "%.0f" : "%.3g") + " s here, beyond the limit of " +
                format_number(g_max_seconds, "%g") + " s (" + option_label("control.max_seconds") + " raises it)");
  int n = int(std::lround(seconds * kFps));
  for (int i = 0; i < n; ++i) s.frames.push_back(at(i / kFps));
}

ControlFrame lerp(const ControlFrame& a, const ControlFrame& b, double w) {
  return {a.sideways + (b.sideways - a.sideways) * w, a.forward + (b.forward - a.forward) * w, a.turn + (b.turn - a.turn) * w};
}

// Where the part sets each channel: a segment's own key, or the keyframe
// point with the most extreme value of it (warnings point there).
void record_key_lines(const Ctx& c, const toml::table& t, ControlPart& part) {
  struct Key {
    const char* name;
    int ControlPart::*line;
  };
  for (const Key k :
       {Key{"sideways", &ControlPart::sideways_line}, Key{"forward", &ControlPart::forward_line}, Key{"turn", &ControlPart::turn_line}}) {
    if (const toml::node* n = t.get(k.name)) part.*k.line = c.line(*n);
    const toml::array* points = t["points"].as_array();
    if (!points || !points->is_array_of_tables()) continue;
    double most = -1;
    for (const toml::node& point : *points)
      if (const toml::node* n = point.as_table()->get(k.name))
        if (auto v = n->value<double>(); v && std::abs(*v) > most) {
          most = std::abs(*v);
          part.*k.line = c.line(*n);
        }
  }
}

ControlFrame last_or_rest(const ControlSignal& s) { return s.frames.empty() ? ControlFrame{} : s.frames.back(); }

void add_segment(const Ctx& c, const toml::table& t, const std::string& part, ControlSignal& s) {
  check_keys(c, t, part, {"duration", "forward", "sideways", "turn", "ease"});
  double duration = required(c, t, t, part, "duration", 1.0 / kFps, 3600);
  ControlFrame target{number(c, t, part, "sideways", 0, -20, 20), number(c, t, part, "forward", 0, -20, 20),
                      number(c, t, part, "turn", 0, -1080, 1080)};
  double ease = std::min(duration, number(c, t, part, "ease", 0.3, 0, 60));
  ControlFrame from = last_or_rest(s);
  push_seconds(c, t, part, s, duration, [&](double time) { return ease > 0 ? lerp(from, target, ease_in_out(time / ease)) : target; });
}

void add_keyframes(const Ctx& c, const toml::table& t, const std::string& part, ControlSignal& s) {
  check_keys(c, t, part, {"points"});
  const toml::array* pts = t["points"].as_array();
  if (!pts || pts->empty()) c.error(t, part + ".points", "expected an array of {time, forward, sideways, turn} tables");
  std::vector<std::pair<double, ControlFrame>> keys;
  for (size_t i = 0; i < pts->size(); ++i) {
    const toml::table* k = (*pts)[i].as_table();
    std::string name = part + ".points[" + std::to_string(i) + "]";
    if (!k) c.error((*pts)[i], name, "expected a table {time = ..., forward = ...}");
    check_keys(c, *k, name, {"time", "forward", "sideways", "turn"});
    ControlFrame prev = keys.empty() ? last_or_rest(s) : keys.back().second;
    double time = required(c, *k, (*pts)[i], name, "time", 0, 3600);
    if (!keys.empty() && time <= keys.back().first)
      c.error((*pts)[i], name + ".time", "times must increase (previous " + std::to_string(keys.back().first) + ")");
    keys.push_back({time,
                    {number(c, *k, name, "sideways", prev.sideways, -20, 20), number(c, *k, name, "forward", prev.forward, -20, 20),
                     number(c, *k, name, "turn", prev.turn, -1080, 1080)}});
  }
  // Before the first key: ease from where the signal was; then smooth steps between keys.
  std::vector<std::pair<double, ControlFrame>> all;
  all.push_back({0.0, last_or_rest(s)});
  for (auto& k : keys)
    if (k.first > 0)
      all.push_back(k);
    else
      all[0].second = k.second;
  if (all.size() < 2) c.error(t, part + ".points", "expected at least one key after time 0");
  push_seconds(c, t, part, s, all.back().first, [&](double time) {
    size_t i = 1;
    while (i + 1 < all.size() && time >= all[i].first) ++i;
    double w = (time - all[i - 1].first) / (all[i].first - all[i - 1].first);
    return lerp(all[i - 1].second, all[i].second, ease_in_out(w));
  });
}

// Steers a unicycle along the waypoints: heading toward the current target
// with a turn rate limited to max_turn, slowing for sharp turns, and braking
// to a stop on the last point.
void add_path(const Ctx& c, const toml::table& t, const std::string& part, ControlSignal& s) {
  check_keys(c, t, part, {"points", "speed", "max_turn", "radius"});
  const toml::array* pts = t["points"].as_array();
  if (!pts || pts->size() < 2) c.error(t, part + ".points", "expected at least two [x, z] ground points (metres)");
  std::vector<std::array<double, 2>> p;
  for (size_t i = 0; i < pts->size(); ++i) {
    const toml::array* xz = (*pts)[i].as_array();
    std::string name = part + ".points[" + std::to_string(i) + "]";
    auto coord = [&](size_t k) -> double {
      const toml::node& n = (*xz)[k];
      if (auto f = n.value<double>()) return *f;
      c.error(n, name, "expected numbers [x, z]");
    };
    if (!xz || xz->size() != 2) c.error((*pts)[i], name, "expected [x, z]");
    p.push_back({coord(0), coord(1)});
  }
  double speed = required(c, t, t, part, "speed", 0.05, 15);
  double max_turn = number(c, t, part, "max_turn", 120, 1, 1080) * kPi / 180;
  double radius = number(c, t, part, "radius", 0.4, 0.05, 10);
  const double decel = 1.5, dt = 1 / kFps;  // m/s² braking for the arrival
  double x = p[0][0], z = p[0][1], h = std::atan2(p[1][0] - p[0][0], p[1][1] - p[0][1]);
  if (s.frames.empty()) s.start_x = x, s.start_z = z, s.start_heading = h;
  double v = last_or_rest(s).forward;
  size_t target = 1;
  double turn_prev = last_or_rest(s).turn * kPi / 180;
  for (int guard = 0; guard < int(3600 * kFps); ++guard) {
    double dx = p[target][0] - x, dz = p[target][1] - z, dist = std::hypot(dx, dz);
    bool last = target + 1 == p.size();
    if (!last && dist < radius) {
      ++target;
      continue;
    }
    if (last && dist < 0.05 && v < 0.05) break;
    double err = std::remainder(std::atan2(dx, dz) - h, 2 * kPi);
    // Turn rate toward the target, limited in size and in how fast it may
    // change (6 rad/s², about 340 deg/s²), so a new waypoint never makes a step.
    double turn = std::clamp(4.0 * err, -max_turn, max_turn);
    turn = std::clamp(turn, turn_prev - 6.0 * dt, turn_prev + 6.0 * dt);
    turn_prev = turn;
    double want = speed * std::clamp(std::cos(err), 0.2, 1.0);
    if (last) want = std::min(want, std::sqrt(2 * decel * std::max(0.0, dist - 0.02)));
    v += std::clamp(want - v, -decel * dt * 2, decel * dt * 2);
    s.frames.push_back({0, v, turn * 180 / kPi});
    if (s.seconds() > g_max_seconds)
      c.error(t, part,
              "the control passes the limit of " + format_number(g_max_seconds, "%g") + " s on this path (" +
                  option_label("control.max_seconds") + " raises it)");
    h += turn * dt;
    x += v * dt * std::sin(h);
    z += v * dt * std::cos(h);
    if (guard + 1 == int(3600 * kFps)) c.error(t, part, "the path did not reach its end within an hour of motion");
  }
}

// A file a script names must be there and be a file; the error points at
// the script's line (the reader's own errors point into the file).
void require_named_file(const Ctx& c, const toml::node& where, const std::string& field, const std::filesystem::path& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) c.error(where, field, "no such file: " + file.string());
  if (!std::filesystem::is_regular_file(status)) c.error(where, field, file.string() + " is not a regular file");
}

void add_trace(const Ctx& c, const toml::table& t, const std::string& part, ControlSignal& s) {
  check_keys(c, t, part, {"file", "mode", "max_forward", "max_backward", "max_sideways", "max_turn", "deadzone", "radius"});
  std::filesystem::path file = text(c, t, t, part, "file");
  if (file.is_relative()) file = c.base / file;
  std::string mode = t["mode"].value_or(std::string("gamepad"));
  if (mode != "gamepad" && mode != "touch") c.error(*t.get("mode"), part + ".mode", "expected \"gamepad\" or \"touch\"");
  double max_forward = number(c, t, part, "max_forward", 2.0, 0, 15), max_backward = number(c, t, part, "max_backward", 1.0, 0, 15);
  double max_sideways = number(c, t, part, "max_sideways", 1.0, 0, 15), max_turn = number(c, t, part, "max_turn", 90, 0, 1080);
  double deadzone = number(c, t, part, "deadzone", 0.1, 0, 0.9), radius = number(c, t, part, "radius", 1.0, 1e-6, 1e6);
  require_named_file(c, *t.get("file"), part + ".file", file);
  // CSV: time (s), stick_x (right +), stick_y (forward +), turn (left +); a header line is optional.
  LineReader lines(read_file(file), file.string());
  std::vector<double> times;
  std::vector<ControlFrame> values;
  std::string_view line;
  while (lines.next(line)) {
    auto cols = split_tokens(line, true);
    if (cols.empty() || cols[0][0] == '#') continue;
    if (times.empty() && values.empty() && !cols.empty() && std::isalpha(static_cast<unsigned char>(cols[0][0]))) continue;
    if (cols.size() != 4) fail(lines.where("columns"), "expected 4 values: time, stick_x, stick_y, turn");
    double time = parse_double(cols[0], lines.where("time"));
    if (!times.empty() && time <= times.back()) fail(lines.where("time"), "times must increase");
    double sx = parse_double(cols[1], lines.where("stick_x")), sy = parse_double(cols[2], lines.where("stick_y"));
    double turn = parse_double(cols[3], lines.where("turn"));
    // A gamepad reports each axis in [-1, 1] (a square gate reaches |(1, 1)|
    // on the diagonal, normalized below); beyond is not a stick.
    if (mode == "gamepad")
      for (auto [value, name] : {std::pair{sx, "stick_x"}, std::pair{sy, "stick_y"}, std::pair{turn, "turn"}})
        if (std::abs(value) > 1 + 1e-3) fail(lines.where(name), "expected a stick value in [-1, 1], found " + format_number(value, "%g"));
    if (mode == "touch") sx /= radius, sy /= radius, turn /= radius;  // offsets from the circle's centre
    double mag = std::hypot(sx, sy);
    if (mag > 1) sx /= mag, sy /= mag, mag = 1;
    double gain = mag < deadzone ? 0 : (mag - deadzone) / (1 - deadzone) / std::max(mag, 1e-12);
    turn = std::clamp(turn, -1.0, 1.0);
    turn = std::abs(turn) < deadzone ? 0 : (std::abs(turn) - deadzone) / (1 - deadzone) * (turn > 0 ? 1 : -1);
    double fwd = sy * gain;
    // Stick right (+x) is the character's right, i.e. local −x (left is +x).
    values.push_back({-sx * gain * max_sideways, fwd >= 0 ? fwd * max_forward : fwd * max_backward, turn * max_turn});
    times.push_back(time);
  }
  if (times.size() < 2) fail(Where{file.string(), 0, part}, "a trace needs at least two samples");
  size_t i = 0;
  push_seconds(c, t, part, s, times.back() - times.front(), [&](double time) {
    double at = times.front() + time;
    while (i + 2 < times.size() && at >= times[i + 1]) ++i;
    double w = std::clamp((at - times[i]) / (times[i + 1] - times[i]), 0.0, 1.0);
    return lerp(values[i], values[i + 1], w);
  });
}

void add_replay(const Ctx& c, const toml::node& where, const std::string& clip_text, const ReplayLoader& replay, ControlSignal& s) {
  std::filesystem::path clip = clip_text;
  if (clip.is_relative()) clip = c.base / clip;
  if (!replay) c.error(where, "replay", "replaying a clip is not available here");
  require_named_file(c, where, "replay", clip);
  ControlSignal r = replay(clip, c.line(where));
  if (s.frames.empty()) s.start_x = r.start_x, s.start_z = r.start_z, s.start_heading = r.start_heading;
  s.frames.insert(s.frames.end(), r.frames.begin(), r.frames.end());
}

}  // namespace

void set_max_control_seconds(double seconds) {
  if (!(seconds > 0 && seconds <= 1e7)) fail(Where{"", 0, "control.max_seconds"}, "expected seconds in (0, 1e7]");
  g_max_seconds = seconds;
}
double max_control_seconds() { return g_max_seconds; }

double ease_in_out(double t) { return smoothstep(t); }

ControlSignal parse_control_script(const std::string& text_in, const std::string& name, const std::filesystem::path& base,
                                   const ReplayLoader& replay, ControlScriptInfo* info, const std::vector<std::string>& host_keys) {
  toml::table t = parse_toml(text_in, name);
  ControlScriptInfo local;
  if (!info) info = &local;
  Ctx c;
  c.file = name;
  c.base = base;
  c.info = info;
  check_keys(c, t, "script", {"segment", "keyframes", "path", "trace", "replay", "control"}, host_keys);
  if (const toml::node* n = t.get("control")) {
    auto other = n->value_exact<std::string>();
    if (!other) c.error(*n, "control", "expected the path of a control script");
    for (const char* kind : {"segment", "keyframes", "path", "trace", "replay"})
      if (const toml::node* m = t.get(kind)) c.error(*m, kind, "the control is given twice: by `control = \"...\"` and here");
    std::filesystem::path script = *other;
    if (script.is_relative()) script = base / script;
    if (info->included.size() >= 16) c.error(*n, "control", "scripts include each other more than 16 deep (a cycle?)");
    info->included.push_back(script);
    if (!std::filesystem::exists(script)) c.error(*n, "control", "no such control script: " + script.string());
    return parse_control_script(read_file(script), script.string(), script.parent_path(), replay, info, host_keys);
  }
  // Every part with its line, so parts of different kinds play in file order.
  struct Part {
    int line;
    std::string kind;
    const toml::node* node;
    int index;
  };
  std::vector<Part> parts;
  for (const char* kind : {"segment", "keyframes", "path", "trace", "replay"}) {
    const toml::node* n = t.get(kind);
    if (!n) continue;
    if (std::string(kind) == "replay" && n->is_string()) {
      parts.push_back({c.line(*n), kind, n, -1});
      continue;
    }
    const toml::array* arr = n->as_array();
    if (!arr || !arr->is_array_of_tables())
      c.error(*n, kind, std::string("expected [[") + kind + "]] tables" + (std::string(kind) == "replay" ? " or replay = \"clip\"" : ""));
    for (size_t i = 0; i < arr->size(); ++i) parts.push_back({c.line((*arr)[i]), kind, &(*arr)[i], int(i)});
  }
  if (parts.empty())
    fail(Where{name, 0, "script"}, "empty script: add [[segment]], [[keyframes]], [[path]], [[trace]] or replay = \"clip\"");
  std::sort(parts.begin(), parts.end(), [](const Part& a, const Part& b) { return a.line < b.line; });
  ControlSignal s;
  for (const Part& p : parts) {
    std::string label = p.kind + (p.index >= 0 ? "[" + std::to_string(p.index) + "]" : "");
    s.parts.push_back({s.size(), 0, p.line, label});
    s.parts.back().replayed = p.kind == "replay";
    if (p.kind == "replay" && p.index < 0) {
      add_replay(c, *p.node, *p.node->value<std::string>(), replay, s);
      s.parts.back().count = s.size() - s.parts.back().first;
      continue;
    }
    const toml::table& tab = *p.node->as_table();
    record_key_lines(c, tab, s.parts.back());
    if (p.kind == "segment")
      add_segment(c, tab, label, s);
    else if (p.kind == "keyframes")
      add_keyframes(c, tab, label, s);
    else if (p.kind == "path")
      add_path(c, tab, label, s);
    else if (p.kind == "trace")
      add_trace(c, tab, label, s);
    else {
      check_keys(c, tab, label, {"clip"});
      add_replay(c, tab, text(c, tab, tab, label, "clip"), replay, s);
    }
    s.parts.back().count = s.size() - s.parts.back().first;
  }
  if (info) info->parts = int(parts.size());
  if (s.frames.empty()) fail(Where{name, 0, "script"}, "the script describes no motion (zero duration)");
  return s;
}

ControlSignal read_control_script(const std::filesystem::path& path, const ReplayLoader& replay, ControlScriptInfo* info) {
  return parse_control_script(read_file(path), path.string(), path.parent_path(), replay, info);
}

}  // namespace strider
