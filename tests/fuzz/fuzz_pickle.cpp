// The restricted unpickler (core/pickle.h) on raw bytes: data only, never a call.
#include <vector>

#include "core/pickle.h"
#include "harness.h"

using namespace strider;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<uint8_t> bytes(data, data + size);
  fuzz::expect_only_input_errors([&] { read_pickle(bytes, "input.pkl"); });
  return 0;
}
