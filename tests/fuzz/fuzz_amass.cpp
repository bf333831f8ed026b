// AMASS .npz motions (body/amass.h) on strider's shipped body, through to
// the 21 joints a shot renders.
#include "body/amass.h"
#include "body/body_model.h"
#include "harness.h"

using namespace strider;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const BodyModel body = read_body_npz(default_body_path());
  const auto path = fuzz::write_input(data, size, "amass.npz");
  fuzz::expect_only_input_errors([&] {
    if (!is_amass_npz(path)) return;
    AmassMotion motion = read_amass(path, body);
    amass_joints(body, motion, "amass.npz");
  });
  return 0;
}
