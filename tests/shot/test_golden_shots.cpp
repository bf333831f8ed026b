// The golden-image suite: fixed shots (tests/golden/shots/*.toml) rendered
// with the shipped models and body, their strips, sequence stills, frames
// and AOV EXRs compared with tests/golden/SHOT/... (a pixel fails above
// 24/255, a file above 0.2 % failing pixels). On failure the report, with
// expected/actual/diff images, is build/tests/golden_report/index.html.
// Regenerate on purpose only: STRIDER_UPDATE_GOLDENS=1 (or strider golden --update-goldens).
#include <gtest/gtest.h>

#include <cstdlib>

#include "core/files.h"
#include "shot/golden.h"
#include "test_support.h"

using namespace strider;

namespace {

const std::filesystem::path kGoldens = std::filesystem::path(STRIDER_TEST_DIR) / "golden";

std::vector<std::filesystem::path> golden_shots() {
  std::vector<std::filesystem::path> shots;
  for (auto& e : std::filesystem::directory_iterator(kGoldens / "shots"))
    if (e.path().extension() == ".toml") shots.push_back(e.path());
  std::sort(shots.begin(), shots.end());
  return shots;
}

}  // namespace

TEST(GoldenShots, MatchTheStoredImages) {
  GoldenOptions o;
  o.goldens = kGoldens;
  o.report = std::filesystem::absolute("golden_report");
  const char* update = std::getenv("STRIDER_UPDATE_GOLDENS");
  o.update = update && std::string(update) == "1";
  GoldenReport r = run_golden(golden_shots(), o);
  if (o.update) GTEST_SKIP() << "updated " << r.updated << " goldens in " << kGoldens;
  // Two shots: strip, still and three frames each, plus three AOV EXRs of the world shot.
  EXPECT_EQ(r.files.size(), 13u);
  for (const GoldenFile& f : r.files)
    EXPECT_TRUE(f.passed) << f.shot << "/" << f.file << (f.missing ? ": no golden (STRIDER_UPDATE_GOLDENS=1 makes it)" : "")
                          << ": " << f.failing_share * 100 << " % failing, max difference " << f.max_difference
                          << "; see " << r.index;
}

TEST(GoldenShots, AChangedImageFailsWithADiffReport) {
  // A copy of the goldens with a red block painted into one strip must fail, and say where.
  test::ScratchDir dir;
  const std::filesystem::path goldens = dir / "goldens";
  std::filesystem::create_directories(goldens);
  std::filesystem::copy(kGoldens / "golden_skeleton", goldens / "golden_skeleton", std::filesystem::copy_options::recursive);
  Picture strip = read_picture(goldens / "golden_skeleton" / "strip.png");
  const uint8_t red[3] = {255, 0, 0};
  fill_rect(strip, strip.width / 2, strip.height / 2, 30, 20, red);
  write_picture(goldens / "golden_skeleton" / "strip.png", strip);
  GoldenOptions o;
  o.goldens = goldens;
  o.report = dir / "report";
  GoldenReport r = run_golden({kGoldens / "shots" / "golden_skeleton.toml"}, o);
  EXPECT_EQ(r.failed, 1);
  for (const GoldenFile& f : r.files) EXPECT_EQ(f.passed, f.file != "strip.png") << f.file;
  EXPECT_TRUE(std::filesystem::exists(dir / "report" / "images" / "diff_golden_skeleton_strip.png"));
  EXPECT_NE(read_file(r.index).find("golden_skeleton/strip.png"), std::string::npos);
}

TEST(GoldenShots, AovMosaicShowsEveryChannel) {
  Picture m = aov_mosaic(kGoldens / "golden_world_aov" / "exr" / "00_world" / "frame_00000.exr");
  EXPECT_EQ(m.width, 5 * 96);
  EXPECT_EQ(m.height, 54);
}
