// `strider body` as a user runs it: info on the shipped body, a picture from
// `show` in which the body is actually drawn, and clear errors.
#include <gtest/gtest.h>

#include "compose/picture.h"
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
