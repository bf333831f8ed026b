// Gamepad and touch traces, CSV (time, stick_x, stick_y, turn), read through
// a script's [[trace]] as users give them (control/script.h).
#include "control/script.h"
#include "harness.h"

using namespace strider;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::write_input(data, size, "pad.csv");
  const auto no_replay = [](const std::filesystem::path&, int) { return ControlSignal{}; };
  fuzz::expect_only_input_errors(
      [&] { parse_control_script("[[trace]]\nfile = \"pad.csv\"\n", "trace.toml", fuzz::scratch_dir(), no_replay); });
  return 0;
}
