// The strider binary as a user runs it: outputs, exit status 2 on bad input,
// one clear message, and nothing half written.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "compose/picture.h"
#include "core/hash.h"
#include "core/npz.h"
#include "motion/bvh.h"
#include "motion/pose_fit.h"
#include "motion/synthetic.h"
#include "test_support.h"

using namespace strider;

namespace {

std::filesystem::path walk_bvh(const test::ScratchDir& dir, const std::string& prefix = "", const std::string& name = "walk.bvh") {
  Clip c = joints_to_clip(test::walking_motion(30));
  for (auto& n : c.skeleton.names) n = prefix + n;
  write_bvh(dir / name, c);
  return dir / name;
}

int count_files(const std::filesystem::path& dir) {
  int n = 0;
  for (auto& e : std::filesystem::recursive_directory_iterator(dir)) n += e.is_regular_file();
  return n;
}

}  // namespace

TEST(Cli, HelpListsSubcommands) {
  std::string out;
  EXPECT_EQ(test::run_strider("--help", &out), 0);
  // The "Subcommands:" section, one per line: two spaces, the name, its
  // description. Every command a user can run is there, and each one's own
  // --help works and names it.
  const size_t section = out.find("\nSubcommands:\n");
  ASSERT_NE(section, std::string::npos) << out;
  std::set<std::string> listed;
  std::istringstream lines(out.substr(section + 14));
  for (std::string line; std::getline(lines, line) && line.rfind("  ", 0) == 0;) {
    std::istringstream words(line);
    std::string name, description;
    words >> name;
    std::getline(words, description);
    EXPECT_GT(description.find_first_not_of(' '), 0u) << "no description: " << line;
    listed.insert(name);
  }
  const std::set<std::string> commands{"view", "features", "convert", "export", "train", "eval", "model",
                                       "control", "synth", "body", "render", "batch", "golden", "metrics"};
  EXPECT_EQ(listed, commands) << out;
  EXPECT_NE(out.find("tools/strider test"), std::string::npos) << "the launcher's commands are listed too: " << out;
  for (const std::string& cmd : commands) {
    EXPECT_EQ(test::run_strider(cmd + " --help", &out), 0) << cmd;
    EXPECT_NE(out.find("Usage: "), std::string::npos) << cmd << ":\n" << out;
    EXPECT_NE(out.find(" " + cmd + " [OPTIONS]"), std::string::npos) << cmd << ":\n" << out;
    EXPECT_EQ(out.find("{false}"), std::string::npos) << "CLI11's \"{false}\" default shown by " << cmd << ":\n" << out;
  }
  EXPECT_EQ(test::run_strider("view --help", &out), 0);
  EXPECT_NE(out.find("--camera"), std::string::npos);
}

// OpenImageIO's libraries load with the first image (compose/image_module.h):
// --help and a command that writes no image never map them, and the same
// command asked for a plot does (the dynamic loader's own log says which).
TEST(Cli, OpenImageIoLoadsOnlyWithAnImage) {
  test::ScratchDir dir;
  const std::string script = (std::filesystem::path(STRIDER_TEST_DIR) / ".." / "scenes" / "demo.toml").string();
  auto loads_oiio = [&](const std::string& args) {
    std::string out;
    EXPECT_EQ(test::run_shell("LD_DEBUG=files " + test::strider_binary() + " " + args, &out), 0) << out;
    return out.find("libOpenImageIO") != std::string::npos;
  };
  EXPECT_FALSE(loads_oiio("--help"));
  EXPECT_FALSE(loads_oiio("control " + script + " --model \"\" -o " + (dir / "c.csv").string()));
  EXPECT_TRUE(loads_oiio("control " + script + " --model \"\" --plot " + (dir / "c.png").string()));
  EXPECT_GT(std::filesystem::file_size(dir / "c.png"), 1000u);
}

TEST(Cli, ViewWritesFramesAndStrip) {
  test::ScratchDir dir;
  auto bvh = walk_bvh(dir);
  std::string out;
  int rc = test::run_strider(bvh.string() + " -o " + (dir / "r").string(), &out);
  EXPECT_EQ(rc, 2) << "a missing subcommand is a usage error";
  rc = test::run_strider(
      "view " + bvh.string() + " -o " + (dir / "r").string() + " --size 64x48 --spp 1 --frames 0:10 --fps 30 --camera fixed -q", &out);
  ASSERT_EQ(rc, 0) << out;
  // A one-subject shot: the same folder layout and sidecar as `strider render`.
  for (int i = 0; i < 6; ++i) EXPECT_TRUE(std::filesystem::exists(dir / "r" / "frames" / ("frame_0000" + std::to_string(i) + ".png"))) << i;
  EXPECT_FALSE(std::filesystem::exists(dir / "r" / "frames" / "frame_00006.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "r" / "strip.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "r" / "shot.json"));
  EXPECT_EQ(read_picture(dir / "r" / "frames" / "frame_00000.png").width, 64);
}

TEST(Cli, FeaturesNpzHasTheDocumentedArrays) {
  test::ScratchDir dir;
  auto bvh = walk_bvh(dir);
  std::string out;
  ASSERT_EQ(test::run_strider("features " + bvh.string() + " -o " + (dir / "f.npz").string(), &out), 0) << out;
  NpzArchive a = read_npz(dir / "f.npz");
  EXPECT_EQ(a["features"].shape, (std::vector<size_t>{30, 73}));
  EXPECT_EQ(a["joints"].shape, (std::vector<size_t>{30, 21, 3}));
  EXPECT_EQ(a["contacts"].shape, (std::vector<size_t>{30, 4}));
  EXPECT_EQ(a["fps"].to_doubles("fps")[0], 60);
  EXPECT_EQ(a["source"].to_string("source"), std::filesystem::absolute(bvh).lexically_normal().string());
  EXPECT_EQ(a["source_sha256"].to_string("source_sha256"), sha256_file(bvh));
  // Given relative to the working folder, the source is still recorded absolute (issue 15 item 6).
  ASSERT_EQ(test::run_shell("cd " + dir.path().string() + " && " + test::strider_binary() + " features walk.bvh -o rel.npz", &out), 0)
      << out;
  EXPECT_EQ(read_npz(dir / "rel.npz")["source"].to_string("source"), std::filesystem::absolute(bvh).lexically_normal().string());
}

TEST(Cli, ConvertWritesA21JointBvh) {
  test::ScratchDir dir;
  auto bvh = walk_bvh(dir);
  std::string out;
  ASSERT_EQ(test::run_strider("convert " + bvh.string() + " -o " + (dir / "c.bvh").string(), &out), 0) << out;
  EXPECT_NE(out.find("joint error"), std::string::npos) << out;
  Clip c = read_bvh(dir / "c.bvh");
  EXPECT_EQ(c.frames(), 30);
  EXPECT_EQ(c.skeleton.find("LeftUpLeg"), 2);
}

TEST(Cli, BadInputExitsTwoAndWritesNothing) {
  test::ScratchDir dir;
  auto good = walk_bvh(dir);
  std::string text;
  {
    std::ifstream in(good);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto frames_line = text.find("Frames: 30");
  std::string absurd = text;
  absurd.replace(frames_line, 10, "Frames: 99999999999");
  std::string nan_row = text;
  size_t last_row = nan_row.rfind('\n', nan_row.size() - 2);
  nan_row.replace(last_row + 1, 1, "nan");
  dir.write("absurd.bvh", absurd);
  dir.write("nan.bvh", nan_row);
  dir.write("empty.amc", "");
  walk_bvh(dir, "x_", "rig.bvh");
  struct Case {
    std::string args, expect;
  } cases[] = {
      {"features " + (dir / "missing.bvh").string(), "missing.bvh: no such file"},
      {"features " + (dir / "absurd.bvh").string(), "absurd frame count"},
      {"features " + (dir / "nan.bvh").string(), "nan.bvh:"},
      {"features " + (dir / "rig.bvh").string(), "and pass it as --joint-map"},
      {"features " + (dir / "empty.amc").string(), "empty.asf"},
      {"features " + (dir / "notes.txt").string(), "no such file"},
  };
  for (const Case& c : cases) {
    std::filesystem::path out = dir / "out" / "x.npz";
    std::string output;
    int rc = test::run_strider(c.args + " -o " + out.string(), &output);
    EXPECT_EQ(rc, 2) << c.args << "\n" << output;
    EXPECT_NE(output.find(c.expect), std::string::npos) << output;
    EXPECT_NE(output.find("strider: error:"), std::string::npos) << output;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.args;
    if (std::filesystem::exists(dir / "out")) {
      EXPECT_EQ(count_files(dir / "out"), 0);
    }
  }
  std::string output;
  EXPECT_EQ(test::run_strider("view " + good.string() + " --frames 5:900 -o " + (dir / "v").string(), &output), 2);
  EXPECT_NE(output.find("--frames"), std::string::npos) << output;
  EXPECT_EQ(test::run_strider("view " + good.string() + " --size 64by48", &output), 2);
  EXPECT_NE(output.find("--size"), std::string::npos) << output;
  EXPECT_EQ(test::run_strider("view " + good.string() + " --frames 3:1 -o " + (dir / "v").string(), &output), 2);
  EXPECT_NE(output.find("--frames: range 3:1 is reversed"), std::string::npos) << output;
  // An unknown command is named; control bytes in a path are escaped, not echoed.
  EXPECT_EQ(test::run_strider("rendr scene.toml", &output), 2);
  EXPECT_NE(output.find("unknown command 'rendr' (commands: view,"), std::string::npos) << output;
  EXPECT_EQ(test::run_strider("view '" + (dir / "red\x1b[31m").string() + "'", &output), 2);
  EXPECT_EQ(output.find('\x1b'), std::string::npos) << output;
  EXPECT_NE(output.find("red\\x1b[31m"), std::string::npos) << output;
}
