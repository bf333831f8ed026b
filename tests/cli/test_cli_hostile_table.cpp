// The table-driven hostile-input suite (issue 13, docs/reliability.md):
// every case in tests/cli/hostile/*.toml runs strider in a fresh folder
// holding small valid fixtures (the fuzz seeds, tests/fuzz/seeds/) plus the
// case's own broken files, and must
//   - exit with status 2 (an input error, never a crash or an internal error),
//   - print one line (CLI11's usage errors add "Run with --help") that holds
//     `expect` -- the file, line or field, and what was expected,
//   - leave the folder as it found it: no output, no scratch file.
// A case is
//   [[case]]
//   args = "features bad.bvh -o out/f.npz"    # run in the case's folder
//   expect = "bad.bvh:153: "                  # a part of the one line
//   env = "STRIDER_THREADS=x"                 # optional, before the command
//   files = { "a.toml" = "..." }              # optional, written first
//   edit = { file = "bad.bvh", from = "walk.bvh", replace = ["old", "new", ...] }
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "core/files.h"
#include "test_support.h"

namespace fs = std::filesystem;
using namespace strider;

namespace {

const fs::path kSeeds = fs::path(STRIDER_TEST_DIR) / "fuzz" / "seeds";

// The valid files every case starts from, under the names the tables use.
void write_fixtures(const fs::path& dir) {
  const std::vector<std::pair<std::string, std::string>> fixtures = {
      {"bvh/synthesized.bvh", "walk.bvh"},          {"amc/synthetic.amc", "walk.amc"},
      {"asf/synthetic.asf", "walk.asf"},            {"motion_npz/synthesized.npz", "walk.npz"},
      {"joint_array/synthesized.npy", "walk.npy"},  {"weights/tae.safetensors", "tae.safetensors"},
      {"weights/footsteps.safetensors", "footsteps.safetensors"},
      {"weights/convae.safetensors", "convae.safetensors"},
      {"body_npz/coarse.npz", "body.npz"},          {"amass/walk.npz", "amass.npz"},
      {"gamepad/control_trace.csv", "pad.csv"},     {"control/control_keyframes.toml", "keys.toml"},
      {"joint_map/my_rig.toml", "rig.toml"},
  };
  for (const auto& [from, to] : fixtures) fs::copy_file(kSeeds / from, dir / to);
  write_file_atomic(dir / "walk.toml", "[[segment]]\nduration = 1\nforward = 1.2\n");
}

std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir)) names.insert(fs::relative(e.path(), dir).string());
  return names;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to, bool* found) {
  const size_t at = text.find(from);
  *found = at != std::string::npos;
  if (*found) text.replace(at, from.size(), to);
  return text;
}

void run_table(const std::string& table) {
  const fs::path path = fs::path(STRIDER_TEST_DIR) / "cli" / "hostile" / table;
  const toml::table file = toml::parse_file(path.string());
  const toml::array* cases = file["case"].as_array();
  ASSERT_TRUE(cases && !cases->empty()) << path;
  int n = 0;
  for (const toml::node& node : *cases) {
    const toml::table& c = *node.as_table();
    const std::string args = c["args"].value_or(std::string()), expect = c["expect"].value_or(std::string());
    const std::string where = table + ", case " + std::to_string(++n) + ": " + args;
    ASSERT_FALSE(args.empty() || expect.empty()) << where << ": a case needs args and expect";
    test::ScratchDir dir;
    write_fixtures(dir.path());
    if (const toml::table* files = c["files"].as_table())
      for (const auto& [name, text] : *files) write_file_atomic(dir / std::string(name.str()), text.value_or(std::string()));
    if (const toml::table* edit = c["edit"].as_table()) {
      std::string text = read_file(dir / (*edit)["from"].value_or(std::string()));
      const toml::array* pairs = (*edit)["replace"].as_array();
      ASSERT_TRUE(pairs && pairs->size() % 2 == 0) << where << ": replace holds pairs";
      for (size_t i = 0; i < pairs->size(); i += 2) {
        bool found = false;
        text = replace_all(text, (*pairs)[i].value_or(std::string()), (*pairs)[i + 1].value_or(std::string()), &found);
        ASSERT_TRUE(found) << where << ": the fixture holds no '" << (*pairs)[i].value_or(std::string()) << "'";
      }
      write_file_atomic(dir / (*edit)["file"].value_or(std::string()), text);
    }
    const std::set<std::string> before = listing(dir.path());
    std::string output;
    const int status = test::run_shell("cd '" + dir.path().string() + "' && " + c["env"].value_or(std::string()) +
                                           " timeout 30 " + test::strider_binary() + " " + args,
                                       &output);
    EXPECT_EQ(status, 2) << where << "\n" << output;
    EXPECT_NE(output.find(expect), std::string::npos) << where << "\nexpected: " << expect << "\nfound: " << output;
    const bool usage = output.find("Run with --help") != std::string::npos;
    EXPECT_EQ(std::count(output.begin(), output.end(), '\n'), usage ? 2 : 1) << where << ": one line\n" << output;
    const std::set<std::string> after = listing(dir.path());
    std::vector<std::string> left;
    std::set_difference(after.begin(), after.end(), before.begin(), before.end(), std::back_inserter(left));
    EXPECT_TRUE(left.empty()) << where << ": left " << left.front();
  }
}

}  // namespace

TEST(HostileTable, Bvh) { run_table("bvh.toml"); }
TEST(HostileTable, AsfAmc) { run_table("asf_amc.toml"); }
TEST(HostileTable, JointMaps) { run_table("joint_maps.toml"); }
TEST(HostileTable, ControlScripts) { run_table("control.toml"); }
TEST(HostileTable, GamepadTraces) { run_table("gamepad.toml"); }
TEST(HostileTable, Shots) { run_table("shots.toml"); }
TEST(HostileTable, Manifests) { run_table("manifests.toml"); }
TEST(HostileTable, Flags) { run_table("flags.toml"); }
TEST(HostileTable, ArraysAndWeights) { run_table("arrays_weights.toml"); }
