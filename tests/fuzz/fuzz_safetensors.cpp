// safetensors files: header, ranges, dtypes (core/safetensors.h).
#include "harness.h"
#include "core/safetensors.h"
using namespace strider;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = fuzz::write_input(data, size, "tensors.safetensors");
  fuzz::expect_only_input_errors([&] { read_safetensors(path); });
  return 0;
}
