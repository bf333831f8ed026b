// The AOV EXR: every channel comes back as written, and the same frame is
// the same bytes at any time (no write date in the header), so goldens and
// batch shards can compare files. The header's camera matrices, read back
// with OpenEXR itself, send a point a camera ray hits to that ray's pixel.
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <tuple>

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
  write_exr_aovs(dir / "f.exr", im, a, Camera{});
  ExrChannels e = read_exr_channels(dir / "f.exr");
  ASSERT_EQ(e.width, 5);
  EXPECT_FLOAT_EQ(e.at(0, 0, "Z"), AovImage::kSkyDepth);
  EXPECT_FLOAT_EQ(e.at(2, 1, "Z"), 1.5f + 7.0f);
  EXPECT_FLOAT_EQ(e.at(2, 1, "id"), 1.0f);
  EXPECT_FLOAT_EQ(e.at(2, 1, "G"), 0.1f + 0.07f);
  EXPECT_FLOAT_EQ(e.at(4, 2, "N.Y"), 1.0f);
  EXPECT_FLOAT_EQ(e.at(4, 2, "albedo.B"), 0.5f);
  a.width = 4;
  EXPECT_ANY_THROW(write_exr_aovs(dir / "bad.exr", im, a, Camera{}));  // sizes disagree: an error, no file
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.exr"));
}

TEST(ExrAovs, SameFrameSameBytesAtAnyTime) {
  test::ScratchDir dir;
  Image im(4, 4);
  AovImage a;
  fill(im, a);
  write_exr_aovs(dir / "a.exr", im, a, Camera{});
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // past a header timestamp's resolution
  write_exr_aovs(dir / "b.exr", im, a, Camera{});
  EXPECT_EQ(read_file(dir / "a.exr"), read_file(dir / "b.exr"));
}

TEST(ExrAovs, HeaderCameraProjectsRayHitsToTheirPixels) {
  test::ScratchDir dir;
  const int w = 8, h = 6;
  Image im(w, h);
  AovImage a;
  fill(im, a);
  Camera cam;
  cam.eye = {1.5f, 1.2f, -3.f}, cam.target = {0.2f, 0.9f, 0.4f}, cam.vfov_deg = 35;
  write_exr_aovs(dir / "cam.exr", im, a, cam);
  // OpenEXR's own reader and Imath's row-vector products, as a compositor does.
  Imf::InputFile file((dir / "cam.exr").c_str());
  ASSERT_TRUE(Imf::hasWorldToCamera(file.header()));
  ASSERT_TRUE(Imf::hasWorldToNDC(file.header()));
  const Imath::M44f to_cam = Imf::worldToCamera(file.header()), to_ndc = Imf::worldToNDC(file.header());
  const CameraRays rays(cam, w, h);
  for (auto [px, py, t] : {std::tuple{0.5f, 0.5f, 2.f}, {7.5f, 5.5f, 4.f}, {3.f, 2.f, 7.5f}, {8.f, 0.f, 3.f}}) {
    const Ray r = rays.at(px, py);
    const glm::vec3 p = r.origin + t * r.direction;
    Imath::V3f ndc, c;
    to_ndc.multVecMatrix(Imath::V3f(p.x, p.y, p.z), ndc);  // divides by w
    to_cam.multVecMatrix(Imath::V3f(p.x, p.y, p.z), c);
    EXPECT_NEAR(ndc.x, px / w, 1e-5) << px << "," << py;
    EXPECT_NEAR(ndc.y, py / h, 1e-5) << px << "," << py;
    EXPECT_NEAR(c.length(), t, 1e-4);  // a rigid move: distances from the eye stay
    EXPECT_GT(c.z, 0) << "in front of the camera: +z";
    EXPECT_EQ(c.x > 0, px > w / 2.f) << "+x is the image's right";
    EXPECT_EQ(c.y > 0, py < h / 2.f) << "+y is the image's up";
  }
  ExrChannels e = read_exr_channels(dir / "cam.exr");
  EXPECT_FLOAT_EQ(e.floats.at("strider:verticalFov"), 35.f);
  ASSERT_EQ(e.matrices.at("worldToNDC").size(), 16u);
}
