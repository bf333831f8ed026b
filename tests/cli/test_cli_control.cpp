// `strider control` as a user runs it, and every shipped script in scenes/.
#include <gtest/gtest.h>

#include "core/files.h"
#include "test_support.h"

using namespace strider;

TEST(CliControl, SummaryPlotAndCsv) {
  test::ScratchDir dir;
  auto script = dir.write("walk.toml", "[[segment]]\nduration = 2\nforward = 1.0\n[[segment]]\nduration = 1\nturn = 30\n");
  std::string out;
  ASSERT_EQ(
      test::run_strider("control " + script.string() + " --plot " + (dir / "c.png").string() + " -o " + (dir / "c.csv").string(), &out), 0)
      << out;
  EXPECT_NE(out.find("3.00 s, 180 frames"), std::string::npos) << out;
  EXPECT_TRUE(std::filesystem::exists(dir / "c.png"));
  std::string csv = read_file(dir / "c.csv");
  EXPECT_EQ(csv.rfind("time_s,sideways_m_s,forward_m_s,turn_deg_s,x_m,z_m\n", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 181);
  auto bad = dir.write("bad.toml", "[[segment]]\nduration = 1\nfoward = 2\n");
  EXPECT_EQ(test::run_strider("control " + bad.string() + " --plot " + (dir / "bad.png").string(), &out), 2);
  EXPECT_NE(out.find("bad.toml:3: segment[0].foward: unknown key"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.png"));
}

TEST(CliControl, EveryShippedScriptReads) {
  std::filesystem::path scenes = std::filesystem::path(STRIDER_TEST_DIR) / ".." / "scenes";
  int read = 0;
  std::string left_out;
  for (auto& e : std::filesystem::directory_iterator(scenes)) {
    if (e.path().extension() != ".toml") continue;
    std::string text = read_file(e.path());
    if (text.find("replay") != std::string::npos && test::cmu_dir().empty()) {
      left_out += " " + e.path().filename().string();
      continue;
    }
    std::string out;
    EXPECT_EQ(test::run_strider("control -q " + e.path().string(), &out), 0) << e.path() << ": " << out;
    ++read;
  }
  EXPECT_GE(read, 4);
  // The replays need ../shared: without it the test says so as a skip
  // (counted by .ci/run), not silently.
  if (!left_out.empty()) GTEST_SKIP() << "the others read; these replay ../shared/mocap/cmu, which is not here:" << left_out;
}
