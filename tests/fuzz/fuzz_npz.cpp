// .npz archives, stored or deflated (core/npz.h).
#include "harness.h"
#include "core/npz.h"
using namespace strider;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = fuzz::write_input(data, size, "arrays.npz");
  fuzz::expect_only_input_errors([&] { read_npz(path); });
  return 0;
}
