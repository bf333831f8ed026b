// strider's motion .npz as a motion file (motion/load.h): joints, fps.
#include "harness.h"
#include "motion/load.h"
using namespace strider;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = fuzz::write_input(data, size, "motion.npz");
  fuzz::expect_only_input_errors([&] { load_motion(path); });
  return 0;
}
