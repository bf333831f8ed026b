// Shot files, TOML (shot/shot_file.h): the control part, subjects, layout,
// quality, outputs. Paths inside resolve against the scratch folder.
#include "harness.h"
#include "shot/shot_file.h"

using namespace strider;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = fuzz::write_input(data, size, "shot.toml");
  fuzz::expect_only_input_errors([&] { read_shot(path); });
  return 0;
}
