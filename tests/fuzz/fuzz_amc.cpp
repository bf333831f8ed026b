// AMC motion over a fixed, CMU-named skeleton (tests/fuzz/skeleton.asf), all
// the way to the 21 joints: the reader, rig detection, bind-pose and teleport
// checks, resampling (motion/load.h).
#include "harness.h"
#include "motion/load.h"
using namespace strider;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = fuzz::write_input(data, size, "motion.amc");
  LoadOptions options;
  options.skeleton = STRIDER_SOURCE_DIR "/tests/fuzz/skeleton.asf";
  fuzz::expect_only_input_errors([&] { load_motion(path, options); });
  return 0;
}
