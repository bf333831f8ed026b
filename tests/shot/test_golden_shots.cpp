// The golden-image suite: fixed shots (tests/golden/shots/*.toml) rendered
// with the shipped models and body, their strips, sequence stills, frames
// and AOV EXRs compared with tests/golden/SHOT/... (a pixel fails above
// 24/255, a file above 0.2 % failing pixels). On failure the report, with
// expected/actual/diff images, is build/tests/golden_report/index.html.
// Regenerate on purpose only: STRIDER_UPDATE_GOLDENS=1 (or strider golden --update-goldens).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "compose/exr_aovs.h"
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
  double largest_mean = 0;
  for (const GoldenFile& f : r.files) {
    EXPECT_TRUE(f.passed) << f.shot << "/" << f.file << (f.missing ? ": no golden (STRIDER_UPDATE_GOLDENS=1 makes it)" : "") << ": "
                          << f.failing_share * 100 << " % failing, max difference " << f.max_difference << ", mean difference "
                          << f.mean_difference << "; see " << r.index;
    largest_mean = std::max(largest_mean, f.mean_difference);
  }
  // How far this machine's renders are from the goldens (docs/shots.md: the mean bound is 1/255).
  RecordProperty("largest_mean_difference", std::to_string(largest_mean));
  std::printf("largest mean difference from the goldens: %.4f/255\n", largest_mean);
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
  // Each tile shows its own channel, pixel for pixel, mapped as golden.h
  // says: an EXR whose left and right halves hold known values.
  test::ScratchDir dir;
  const int w = 4, h = 2;
  Image beauty(w, h);
  AovImage a;
  a.width = w, a.height = h;
  a.depth.assign(size_t(w * h), 0.f), a.normal.assign(size_t(w * h) * 3, 0.f), a.albedo.assign(size_t(w * h) * 3, 0.f);
  a.id.assign(size_t(w * h), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool right = x >= w / 2;
      const size_t i = size_t(y * w + x);
      for (int c = 0; c < 3; ++c) beauty.at(x, y)[c] = right ? 0.8f : 0.05f;
      a.depth[i] = right ? AovImage::kSkyDepth : 5.f;
      const float n[3] = {1, 0, -1}, albedo[3] = {0.1f, 0.5f, 0.9f};
      for (int c = 0; c < 3; ++c) a.normal[i * 3 + c] = right ? -n[c] : n[c], a.albedo[i * 3 + c] = right ? 0 : albedo[c];
      a.id[i] = right ? 0 : 3;
    }
  write_exr_aovs(dir / "known.exr", beauty, a, Camera{});
  Picture k = aov_mosaic(dir / "known.exr");
  ASSERT_EQ(k.width, 5 * w);
  ASSERT_EQ(k.height, h);
  auto px = [&](int tile, int x, int y, int c) { return int(k.at(tile * w + x, y)[c]); };
  const int normal_left[3] = {255, 128, 0}, normal_right[3] = {0, 128, 255}, albedo_left[3] = {26, 128, 230},
            id_left[3] = {(3 * 97) & 255, (3 * 57) & 255, (3 * 151) & 255};
  for (int y = 0; y < h; ++y) {
    EXPECT_LT(px(0, 0, y, 0), px(0, 3, y, 0)) << "beauty: the brighter half is brighter";
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(px(1, 0, y, c), 94) << "depth 5 m: exp(-5/5) of white";
      EXPECT_EQ(px(1, 3, y, c), 0) << "sky: black";
      EXPECT_EQ(px(2, 0, y, c), normal_left[c]) << "normal (1, 0, -1) as 0.5 + 0.5 n";
      EXPECT_EQ(px(2, 3, y, c), normal_right[c]);
      EXPECT_EQ(px(3, 0, y, c), albedo_left[c]) << "albedo (0.1, 0.5, 0.9)";
      EXPECT_EQ(px(3, 3, y, c), 0);
      EXPECT_EQ(px(4, 0, y, c), id_left[c]) << "id 3's colour";
      EXPECT_EQ(px(4, 3, y, c), 0) << "background id 0";
    }
  }
}
