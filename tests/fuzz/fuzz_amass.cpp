// AMASS .npz motions (body/amass.h) on strider's body, through to the 21
// joints a shot renders. The body is the shipped one generated on its coarsest
// grid (the body_npz seed): the same joints, shapes and shape names, so the
// reader takes the same paths, but shaping it twice per input costs a few
// hundred vertices instead of the shipped mesh's thousands, which is most of
// an input's time under the sanitizers (docs/reliability.md).
#include "body/amass.h"
#include "body/body_model.h"
#include "harness.h"

using namespace strider;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const BodyModel body = read_body_npz(STRIDER_SOURCE_DIR "/tests/fuzz/seeds/body_npz/coarse.npz");
  const auto path = fuzz::write_input(data, size, "amass.npz");
  fuzz::expect_only_input_errors([&] {
    if (!is_amass_npz(path)) return;
    AmassMotion motion = read_amass(path, body);
    amass_joints(body, motion, "amass.npz");
  });
  return 0;
}
