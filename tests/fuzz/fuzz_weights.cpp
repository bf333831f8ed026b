// strider weights files as each of its three loaders reads them: an
// autoencoder (config checked field by field against the registry), a
// ControlMapper (with the autoencoder it names) and a FootstepNet. A model
// that loads must also run: one reconstruction of a short window.
#include "harness.h"
#include "motion/features.h"
#include "synth/control_mapper_file.h"
#include "synth/footstep_net.h"
#include "synth/model_file.h"

using namespace strider;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = fuzz::write_input(data, size, "model.safetensors");
  fuzz::expect_only_input_errors([&] {
    ModelFile file = load_model(path);
    MatrixF x = MatrixF::Zero(16, kFeatures), y;
    file.model->reconstruct(x, 1, y);
  });
  fuzz::expect_only_input_errors([&] { load_control_mapper(path); });
  fuzz::expect_only_input_errors([&] { load_footstep_net(path); });
  return 0;
}
