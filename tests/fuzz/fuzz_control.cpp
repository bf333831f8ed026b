// Control scripts, TOML (control/script.h): segments, keyframes, waypoint
// paths, traces and replays mixed in one file. A replay stands for a fixed
// two-second walk; the clip readers have targets of their own.
#include "control/script.h"
#include "harness.h"

using namespace strider;

ControlSignal fixed_replay(const std::filesystem::path&, int) {
  ControlSignal walk;
  walk.frames.assign(120, from_feature_units(0, 0.02, 0));
  return walk;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expect_only_input_errors([&] { parse_control_script(text, "script.toml", fuzz::scratch_dir(), fixed_replay); });
  return 0;
}
