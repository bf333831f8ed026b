// `strider body` as a user runs it: info on the shipped body, a picture from
// `show` in which the body is actually drawn, and clear errors.
#include <gtest/gtest.h>

#include "compose/picture.h"
#include "core/files.h"
#include "core/npz.h"
#include "test_support.h"

using namespace strider;

namespace {
const std::filesystem::path kBody = std::filesystem::path(STRIDER_TEST_DIR) / ".." / "smpl" / "strider_neutral.npz";
}

TEST(CliBody, InfoDescribesTheShippedBody) {
  std::string out;
  ASSERT_EQ(test::run_strider("body info " + kBody.string(), &out), 0) << out;
  EXPECT_NE(out.find("watertight: yes"), std::string::npos) << out;
  EXPECT_NE(out.find("8 shapes (named)"), std::string::npos) << out;
  EXPECT_NE(out.find("β7 belly"), std::string::npos) << out;
}

TEST(CliBody, ShowDrawsTheBody) {
  test::ScratchDir dir;
  std::string out;
  ASSERT_EQ(test::run_strider("body show -q " + kBody.string() + " --shapes 1 -o " + (dir / "show.png").string(), &out), 0) << out;
  Picture p = read_picture(dir / "show.png");
  // Four panels (rest, posed, shape −2 and +2) side by side.
  EXPECT_GT(p.width, 3 * p.height);
  // The body is drawn: the middle of the first panel holds skin-coloured,
  // not sky or checker-grey, pixels (red clearly above blue).
  int skin = 0;
  const int panel = p.width / 4;
  for (int y = p.height / 3; y < 2 * p.height / 3; ++y)
    for (int x = panel / 3; x < 2 * panel / 3; ++x) {
      const uint8_t* px = p.at(x, y);
      skin += px[0] > px[2] + 12;
    }
  EXPECT_GT(skin, 200);
}

TEST(CliBody, NotABodyIsAClearError) {
  test::ScratchDir dir;
  write_npz(dir / "x.npz", {{"v_template", npy_float64({0, 0, 0}, {1, 3})}});
  std::string out;
  EXPECT_EQ(test::run_strider("body info " + (dir / "x.npz").string(), &out), 2);
  EXPECT_NE(out.find("x.npz: v_template: expected shape (V, 3)"), std::string::npos) << out;
  EXPECT_EQ(test::run_strider("body show " + (dir / "missing.npz").string() + " -o " + (dir / "s.png").string(), &out), 2);
  EXPECT_NE(out.find("missing.npz"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "s.png"));
}

TEST(CliBody, ViewRendersTheFittedBody) {
  if (test::cmu_dir().empty()) GTEST_SKIP() << "needs ../shared/mocap/cmu";
  test::ScratchDir dir;
  std::string out;
  const std::string clip = (test::cmu_dir() / "asfamc" / "16_15.amc").string();
  ASSERT_EQ(test::run_strider("view " + clip + " --body-file " + kBody.string() + " --strip-only --strip 2 --size 96x64 --spp 1 -o " +
                                  (dir / "v").string(),
                              &out),
            0)
      << out;
  EXPECT_TRUE(std::filesystem::exists(dir / "v" / "strip.png"));
  // The fit is reported and close: a 2-frame summary of the error in mm.
  size_t at = out.find("body fitted to the joints: mean error ");
  ASSERT_NE(at, std::string::npos) << out;
  double mean_mm = std::stod(out.substr(at + 38));
  EXPECT_LT(mean_mm, 2.0) << "measured 1.1 mm on 16_15 (docs/body.md: 1.2 mm over the test subjects): " << out;
  EXPECT_EQ(test::run_strider("view " + clip + " --body-file " + (dir / "none.npz").string() + " -o " + (dir / "w").string(), &out), 2);
  EXPECT_NE(out.find("none.npz"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "w")) << "nothing left behind";
  // --body is a flag: the clip after it stays the clip (issue 17: it used to be taken as the body file).
  ASSERT_EQ(test::run_strider(
                "view --body " + clip + " --frames 0:0 --strip-only --strip 1 --size 64x48 --spp 1 -o " + (dir / "f").string(), &out),
            0)
      << out;
  EXPECT_TRUE(std::filesystem::exists(dir / "f" / "strip.png"));
}

TEST(CliBody, ExportWritesAGlbAndRefusesOtherNames) {
  if (test::cmu_dir().empty()) GTEST_SKIP() << "needs ../shared/mocap/cmu";
  test::ScratchDir dir;
  std::string out;
  const std::string clip = (test::cmu_dir() / "asfamc" / "16_15.amc").string();
  ASSERT_EQ(test::run_strider("export " + clip + " --body " + kBody.string() + " -o " + (dir / "w.glb").string(), &out), 0) << out;
  EXPECT_NE(out.find("24 joints, 235 frames"), std::string::npos) << out;
  EXPECT_EQ(read_file(dir / "w.glb").substr(0, 4), "glTF") << "binary glTF magic";
  EXPECT_EQ(test::run_strider("export " + clip + " -o " + (dir / "w.gltf").string(), &out), 2);
  EXPECT_NE(out.find("--out: expected a .glb or .npz file name, found"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "w.gltf"));
}

TEST(CliBody, TheDemoBodyNeverFoldsOver) {
  // The demo's synthesized stop (frames 536–537) once had a joint's fitted
  // twist flip between neighbouring frames; the temporal smoothing averaged
  // the two sides and the upper body folded over, 438 mm off its joints, in
  // the main command's video. A smoothed frame now keeps its own fit there.
  test::ScratchDir dir;
  std::string out;
  const std::filesystem::path root = std::filesystem::path(STRIDER_TEST_DIR) / "..";
  ASSERT_EQ(test::run_strider("synth -q " + (root / "scenes" / "demo.toml").string() + " --models " + (root / "models").string() +
                                  " -o " + (dir / "demo.npz").string(),
                              &out),
            0)
      << out;
  ASSERT_EQ(test::run_strider("view " + (dir / "demo.npz").string() + " --body-file " + kBody.string() +
                                  " --strip-only --strip 1 --size 64x48 --spp 1 -o " + (dir / "v").string(),
                              &out),
            0)
      << out;
  const size_t at = out.find(" mm, max ");
  ASSERT_NE(at, std::string::npos) << out;
  EXPECT_LT(std::stod(out.substr(at + 9)), 150.0) << "measured 89.8 mm (437.7 before the fix; 133.3 with the latent low-pass of one width): " << out;
}
