// BVH files of any rig, all the way to the 21 joints (motion/load.h).
#include "harness.h"
#include "motion/load.h"
using namespace strider;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = fuzz::write_input(data, size, "motion.bvh");
  fuzz::expect_only_input_errors([&] { load_motion(path); });
  return 0;
}
