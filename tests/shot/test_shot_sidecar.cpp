// shot.json's inputs: the model files a shot's subjects read are the ones
// synthesis loads, so its input hash changes when they do.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/files.h"
#include "shot/shot_file.h"
#include "shot/shot_sidecar.h"
#include "synth/control_mapper.h"
#include "synth/control_mapper_file.h"
#include "synth/transformer_ae.h"
#include "test_support.h"

using namespace strider;

namespace {
bool has(const std::vector<std::filesystem::path>& files, const std::filesystem::path& p) {
  return std::find(files.begin(), files.end(), p.lexically_normal()) != files.end();
}
}  // namespace

// The mapper names its autoencoder; the shot hashes that file, not
// models/KIND.safetensors beside it (which synthesis never reads).
TEST(ShotSidecar, HashesTheAutoencoderTheMapperNames) {
  test::ScratchDir dir;
  TransformerAEConfig tc;
  tc.dim = 8, tc.heads = 2, tc.ff = 8, tc.latent = 4, tc.max_time = 12;
  TransformerAE ae(tc);
  ControlMapperConfig c = mapper_config_for(ae, 1);
  c.hidden = {4};
  ControlMapper mapper(c);
  mapper.init(1);
  write_file_atomic(dir / "models" / "own" / "mine.safetensors", "an autoencoder");
  write_file_atomic(dir / "models" / "tae.safetensors", "not the one used");
  save_control_mapper(dir / "models" / "tae_mapper.safetensors", mapper, dir / "models" / "own" / "mine.safetensors", {});
  ShotSpec shot =
      read_shot(dir.write("s.toml", "[[segment]]\nduration = 1.0\nforward = 1.0\n[[subject]]\nkind = \"tae\"\nshow = \"skeleton\"\n"));
  ShotPaths paths{dir / "models", dir / "data"};
  std::vector<std::filesystem::path> files = shot_model_files(shot, paths);
  EXPECT_TRUE(has(files, dir / "models" / "footsteps.safetensors"));
  EXPECT_TRUE(has(files, dir / "models" / "tae_mapper.safetensors"));
  EXPECT_TRUE(has(files, dir / "models" / "own" / "mine.safetensors"));
  EXPECT_FALSE(has(files, dir / "models" / "tae.safetensors"));
  EXPECT_EQ(files.size(), 3u);
}
