// Batch manifests, TOML (shot/batch.h): out, file and glob entries, with
// their containment to the manifest's folder.
#include "harness.h"
#include "shot/batch.h"

using namespace strider;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = fuzz::write_input(data, size, "batch.toml");
  fuzz::expect_only_input_errors([&] {
    std::filesystem::path out_root;
    manifest_shots(path, &out_root);
  });
  return 0;
}
