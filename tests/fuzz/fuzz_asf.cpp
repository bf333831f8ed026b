// ASF skeletons (motion/asf_amc.h).
#include "harness.h"
#include "motion/asf_amc.h"
using namespace strider;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = fuzz::write_input(data, size, "skeleton.asf");
  fuzz::expect_only_input_errors([&] { read_asf(path); });
  return 0;
}
