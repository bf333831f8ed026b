// The AOV EXR: every channel comes back as written, and the same frame is
// the same bytes at any time (no write date in the header), so goldens and
// batch shards can compare files.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "compose/exr_aovs.h"
#include "core/files.h"
#include "test_support.h"

using namespace strider;

namespace {

void fill(Image& im, AovImage& a) {
  a.width = im.width, a.height = im.height;
  const size_t n = size_t(im.width) * size_t(im.height);
  a.depth.resize(n), a.normal.resize(3 * n), a.albedo.resize(3 * n), a.id.resize(n);
  for (size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      im.rgb[3 * i + size_t(c)] = 0.1f * float(c) + 0.01f * float(i);
      a.normal[3 * i + size_t(c)] = c == 1 ? 1.0f : 0.0f;
      a.albedo[3 * i + size_t(c)] = 0.5f;
    }
    a.depth[i] = i == 0 ? AovImage::kSkyDepth : 1.5f + float(i);
    a.id[i] = uint32_t(i % 3);
  }
}

}  // namespace

TEST(ExrAovs, RoundTripsEveryChannel) {
  test::ScratchDir dir;
  Image im(5, 3);
  AovImage a;
  fill(im, a);
  write_exr_aovs(dir / "f.exr", im, a);
  ExrChannels e = read_exr_channels(dir / "f.exr");
  ASSERT_EQ(e.width, 5);
  EXPECT_FLOAT_EQ(e.at(0, 0, "Z"), AovImage::kSkyDepth);
  EXPECT_FLOAT_EQ(e.at(2, 1, "Z"), 1.5f + 7.0f);
  EXPECT_FLOAT_EQ(e.at(2, 1, "id"), 1.0f);
  EXPECT_FLOAT_EQ(e.at(2, 1, "G"), 0.1f + 0.07f);
  EXPECT_FLOAT_EQ(e.at(4, 2, "N.Y"), 1.0f);
  EXPECT_FLOAT_EQ(e.at(4, 2, "albedo.B"), 0.5f);
  a.width = 4;
  EXPECT_ANY_THROW(write_exr_aovs(dir / "bad.exr", im, a));  // sizes disagree: an error, no file
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.exr"));
}

TEST(ExrAovs, SameFrameSameBytesAtAnyTime) {
  test::ScratchDir dir;
  Image im(4, 4);
  AovImage a;
  fill(im, a);
  write_exr_aovs(dir / "a.exr", im, a);
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // past a header timestamp's resolution
  write_exr_aovs(dir / "b.exr", im, a);
  EXPECT_EQ(read_file(dir / "a.exr"), read_file(dir / "b.exr"));
}
