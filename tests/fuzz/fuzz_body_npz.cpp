// Body models, .npz in the official SMPL layout (body/body_model.h).
#include "harness.h"
#include "body/body_model.h"
using namespace strider;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = fuzz::write_input(data, size, "body.npz");
  fuzz::expect_only_input_errors([&] { read_body_npz(path); });
  return 0;
}
