// Every fuzz finding kept in tests/fuzz/regressions/TARGET/ runs through the
// CLI as a user would hand it over: exit status 2, one line naming the file,
// nothing written (docs/reliability.md "Fuzzing"). tools/fuzz.sh replays the
// same inputs through the targets themselves.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>

#include "test_support.h"

namespace fs = std::filesystem;
using namespace strider;

TEST(FuzzRegressions, EveryFindingIsALocatedInputError) {
  // Target -> the file name the input is given as, and the command that reads it.
  const std::map<std::string, std::pair<std::string, std::string>> commands = {
      {"amass", {"finding.npz", "view finding.npz --strip-only -o out"}},
      {"npz", {"finding.npz", "features finding.npz -o out/f.npz"}},
      {"motion_npz", {"finding.npz", "features finding.npz -o out/f.npz"}},
      {"npy", {"finding.npy", "features finding.npy -o out/f.npz"}},
      {"joint_array", {"finding.npy", "features finding.npy -o out/f.npz"}},
      {"bvh", {"finding.bvh", "features finding.bvh -o out/f.npz"}},
      {"control", {"finding.toml", "control finding.toml -o out/c.csv"}},
      {"shot", {"finding.toml", "render finding.toml -o out"}},
      {"weights", {"finding.safetensors", "model info finding.safetensors"}},
      {"safetensors", {"finding.safetensors", "model info finding.safetensors"}},
      {"body_npz", {"finding.npz", "body info finding.npz"}},
  };
  const fs::path root = fs::path(STRIDER_TEST_DIR) / "fuzz" / "regressions";
  int checked = 0;
  for (const auto& target : fs::directory_iterator(root)) {
    const std::string name = target.path().filename().string();
    ASSERT_TRUE(commands.count(name)) << "no command reads fuzz target " << name << "'s findings: add one here";
    const auto& [file, args] = commands.at(name);
    for (const auto& input : fs::directory_iterator(target.path())) {
      test::ScratchDir dir;
      fs::copy_file(input.path(), dir / file);
      std::string output;
      const int status = test::run_shell("cd '" + dir.path().string() + "' && timeout 30 " + test::strider_binary() + " " + args, &output);
      EXPECT_EQ(status, 2) << name << "/" << input.path().filename() << "\n" << output;
      EXPECT_NE(output.find(file), std::string::npos) << output;
      EXPECT_EQ(std::count(output.begin(), output.end(), '\n'), 1) << output;
      EXPECT_FALSE(fs::exists(dir / "out")) << name << ": wrote something";
      ++checked;
    }
  }
  EXPECT_GE(checked, 6);
}
