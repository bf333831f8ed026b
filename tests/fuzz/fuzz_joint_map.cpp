// Joint maps, TOML (motion/rig_map.h).
#include "harness.h"
#include "motion/rig_map.h"
using namespace strider;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = fuzz::write_input(data, size, "rig.toml");
  fuzz::expect_only_input_errors([&] { read_joint_map(path); });
  return 0;
}
