// `strider control` as a user runs it, and every shipped script in scenes/.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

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
    // The summary says what the script asks for: its length in seconds and
    // in 60 fps frames, which agree, and a path the body walks.
    std::string out;
    EXPECT_EQ(test::run_strider("control " + e.path().string(), &out), 0) << e.path() << ": " << out;
    const size_t at = out.find(e.path().string() + ": ");
    ASSERT_NE(at, std::string::npos) << out;
    std::smatch m;
    const std::string summary = out.substr(at, out.find('\n', at) - at);
    ASSERT_TRUE(std::regex_search(summary, m, std::regex(R"(; ([0-9.]+) s, ([0-9]+) frames at 60 fps;.*; path ([0-9.]+) m$)"))) << summary;
    const double seconds = std::stod(m[1]), frames = std::stod(m[2]), path = std::stod(m[3]);
    EXPECT_GE(frames, 60) << summary;
    EXPECT_LE(std::abs(frames - 60 * seconds), 0.5) << summary;  // seconds to 2 decimals
    EXPECT_GT(path, 0.5) << summary;
    ++read;
  }
  EXPECT_GE(read, 4);
  // The replays need ../shared: without it the test says so as a skip
  // (counted by .ci/run), not silently.
  if (!left_out.empty()) GTEST_SKIP() << "the others read; these replay ../shared/mocap/cmu, which is not here:" << left_out;
}
