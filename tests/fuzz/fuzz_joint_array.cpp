// Joint-position arrays (.npy, motion/joint_arrays.h) as a motion file.
#include "harness.h"
#include "motion/load.h"
using namespace strider;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = fuzz::write_input(data, size, "joints.npy");
  fuzz::expect_only_input_errors([&] { load_motion(path); });
  return 0;
}
