// Control scripts (TOML): the control over time as a list of parts played
// one after another in file order, any mix of
//   [[segment]]    duration, forward, sideways (m/s), turn (deg/s), ease (s)
//   [[keyframes]]  points = [{time, forward, sideways, turn}, ...], smooth in between
//   [[path]]       points = [[x, z], ...] on the ground, speed, max_turn: steer along it, stop at the end
//   [[trace]]      file = "pad.csv" (time, stick_x, stick_y, turn) with the stick mapping
//   [[replay]]     clip = "clip.amc": the control signal of a mocap clip
// or a top-level `replay = "clip.amc"`, or `control = "other.toml"`: the
// control is that script. docs/control.md documents every key.
// A shot file (docs/shots.md) is a control script with more tables; the
// reader leaves those to the shot (kShotFileKeys), so every shot file is a
// control script and `strider synth` takes either.
// Errors name the file, the line and the key.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "control/control_signal.h"

namespace strider {

// Turns a clip into its control signal; the caller provides it (control/
// sits below motion/ and cannot read clips itself). `line` is for errors.
using ReplayLoader = std::function<ControlSignal(const std::filesystem::path& clip, int line)>;

inline const std::vector<std::string> kShotFileKeys = {"shot", "subject", "layout", "output"};

struct ControlScriptInfo {
  int parts = 0;
  std::vector<std::filesystem::path> included;  // scripts read through `control = "..."`
};

ControlSignal read_control_script(const std::filesystem::path& path, const ReplayLoader& replay, ControlScriptInfo* info = nullptr);
// The same from TOML text (`name` stands for the file in errors; relative
// paths in it resolve against `base_dir`). `host_keys` are top-level keys
// of a file that embeds the script (a shot file's [shot], [[subject]], ...):
// they are left to the host instead of being reported as unknown.
// `info->files` lists every script read (this one and any `control = ...`).
ControlSignal parse_control_script(const std::string& text, const std::string& name, const std::filesystem::path& base_dir,
                                   const ReplayLoader& replay, ControlScriptInfo* info = nullptr,
                                   const std::vector<std::string>& host_keys = kShotFileKeys);

// The longest control a script may ask for, summed over its parts; past it
// the part that crosses it is a located error. Process-wide, set once at
// start-up (the CLI's --max-seconds, option field control.max_seconds).
constexpr double kDefaultMaxControlSeconds = 3600;
void set_max_control_seconds(double seconds);
double max_control_seconds();

// Smooth 0→1 ramp with zero slope at both ends (smoothstep), t clamped to [0, 1].
double ease_in_out(double t);

}  // namespace strider
