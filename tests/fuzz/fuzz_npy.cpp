// One .npy array, decoded from bytes (core/npz.h).
#include "harness.h"
#include <vector>

#include "core/npz.h"
using namespace strider;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<uint8_t> bytes(data, data + size);
  fuzz::expect_only_input_errors([&] { decode_npy(bytes, "input.npy"); });
  return 0;
}
