// The control signal C of the thesis (§3.3), per frame at 60 fps, in the
// units users think in: sideways and forward speed in m/s (local x is left,
// z forward) and turn rate in deg/s (positive = turning left). The model
// features carry the same three values per frame in m/frame and rad/frame
// (DESIGN.md features [66:69]); to_feature_units converts.
#pragma once
#include <array>
#include <string>
#include <vector>

namespace strider {

struct ControlFrame {
  double sideways = 0, forward = 0, turn = 0;  // m/s, m/s, deg/s
};

// Which part of a script made a run of frames, for messages that point at it.
struct ControlPart {
  int first = 0, count = 0;  // frames
  int line = 0;              // in the script: the part's table
  std::string label;         // "segment[2]", "replay"
  // The script line of the key that sets each channel ("sideways",
  // "forward", "turn") in this part, where one does; 0: none (paths, traces,
  // replays), and messages point at `line`.
  int sideways_line = 0, forward_line = 0, turn_line = 0;
  bool replayed = false;  // a captured clip's own control, which carries its gait (synth/gait_phase.h)
};

struct ControlSignal {
  double fps = 60;
  std::vector<ControlFrame> frames;
  std::vector<ControlPart> parts;
  // Where the character starts (ground x, z in metres) and its heading
  // (radians, atan2(x, z)); a waypoint path or a replayed clip sets them.
  double start_x = 0, start_z = 0, start_heading = 0;

  int size() const { return int(frames.size()); }
  double seconds() const { return frames.size() / fps; }
};

// Whether any part replays a captured clip: only then does the control's
// sway say where the gait cycle is (synth/gait_phase.h).
bool replays_capture(const ControlSignal& signal);

// (sideways m/frame, forward m/frame, yaw rad/frame) of one frame.
std::array<double, 3> to_feature_units(const ControlFrame& c, double fps = 60);
ControlFrame from_feature_units(double vx, double vz, double yaw, double fps = 60);

// The range of each control channel (m/s, m/s, deg/s), e.g. what a model
// was trained on.
struct ControlRange {
  ControlFrame lo{-1e9, -1e9, -1e9}, hi{1e9, 1e9, 1e9};
};

// One line per part and channel that leaves `range`: "FILE:LINE: segment[2].forward:
// reaches 4.50 m/s, beyond the trained range -0.95..3.80 m/s (SOURCE)".
// Each run of frames outside the range is blamed on the part holding its
// most extreme frame (easing out of a fast part into a slow one is the fast
// part's doing), at the line of that part's key for the channel.
std::vector<std::string> range_warnings(const ControlSignal& signal, const ControlRange& range, const std::string& file,
                                        const std::string& source);

// The ground path the signal drives: (x, z) per frame from the start pose,
// integrating like DESIGN.md's root integration (rotate, then advance).
std::vector<std::array<double, 2>> integrate_path(const ControlSignal& signal);

}  // namespace strider
