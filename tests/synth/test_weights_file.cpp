// The weights-file helper the three formats share (synth/weights_file.h):
// the format is checked, and a bad config is a located error, FootstepNet's included.
#include <gtest/gtest.h>

#include "core/error.h"
#include "synth/footstep_net.h"
#include "synth/weights_file.h"
#include "test_support.h"

using namespace strider;

TEST(WeightsFile, FormatAndConfigErrorsNameTheFileAndField) {
  test::ScratchDir dir;
  FootstepNet net(FootstepNetConfig{8, 5, 3});
  net.init(1);
  net.in_norm = {std::vector<float>(3, 0.f), std::vector<float>(3, 1.f)};
  net.out_norm = {std::vector<float>(5, 0.f), std::vector<float>(5, 1.f)};
  save_footstep_net(dir / "steps.safetensors", net, {{"note", "test"}});
  EXPECT_EQ(load_footstep_net(dir / "steps.safetensors").config(), net.config());

  // A FootstepNet whose config asks for a negative width.
  SafeTensors st = read_safetensors(dir / "steps.safetensors");
  st.metadata["config"] = R"({"hidden": 8, "width1": -5, "width2": 3})";
  write_safetensors(dir / "bad.safetensors", st);
  const std::string e = test::input_error_of([&] { load_footstep_net(dir / "bad.safetensors"); });
  EXPECT_NE(e.find("bad.safetensors: config.width1: expected an integer in [1, 1023]"), std::string::npos) << e;

  st.metadata["config"] = "{not json";
  write_safetensors(dir / "bad.safetensors", st);
  EXPECT_NE(test::input_error_of([&] { load_footstep_net(dir / "bad.safetensors"); }).find("__metadata__.config: invalid JSON"), std::string::npos);

  const std::string f = test::input_error_of([&] { read_weights_file(dir / "steps.safetensors", "strider-model-1", "an autoencoder"); });
  EXPECT_NE(f.find("steps.safetensors: __metadata__.format: expected \"strider-model-1\" (an autoencoder)"), std::string::npos) << f;
}
