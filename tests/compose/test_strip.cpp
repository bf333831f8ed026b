#include <gtest/gtest.h>

#include "compose/compare.h"
#include "compose/strip.h"
#include "test_support.h"

using namespace strider;

TEST(Strip, EvenlySpacedFrames) {
  EXPECT_EQ(evenly_spaced(0, 70, 8), (std::vector<int>{0, 10, 20, 30, 40, 50, 60, 70}));
  EXPECT_EQ(evenly_spaced(0, 3, 8), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(evenly_spaced(5, 5, 3), (std::vector<int>{5}));
}

TEST(Strip, LaysOutPanelsWithTitleAndCaptions) {
  std::vector<StripPanel> panels;
  for (int i = 0; i < 3; ++i) panels.push_back({Picture(80, 60, uint8_t(60 * (i + 1))), "t = " + std::to_string(i)});
  Picture strip = make_strip(panels, "clip", 60);
  EXPECT_EQ(strip.width, 4 + 3 * (80 + 4));
  EXPECT_GT(strip.height, 60);
  // The second panel's pixels land where the layout says.
  EXPECT_EQ(strip.at(4 + 84 + 10, 34 + 10)[0], 120);
  // The title was drawn (DejaVu is installed by the launcher): some bright pixels in the bar.
  int bright = 0;
  for (int y = 0; y < 34; ++y)
    for (int x = 0; x < 60; ++x) bright += strip.at(x, y)[0] > 150;
  EXPECT_GT(bright, 10) << "label text missing; is fonts-dejavu-core installed?";
}

TEST(Picture, PngRoundTripIsAtomic) {
  test::ScratchDir dir;
  Picture p(7, 5, 10);
  p.at(3, 2)[1] = 200;
  write_picture(dir / "p.png", p);
  Picture q = read_picture(dir / "p.png");
  EXPECT_EQ(q.rgb, p.rgb);
  int files = 0;
  for ([[maybe_unused]] auto& e : std::filesystem::directory_iterator(dir.path())) files += 1;
  EXPECT_EQ(files, 1) << "no temporary file may remain";
}
