#include <gtest/gtest.h>

#include <cmath>

#include "core/math.h"
#include "core/text.h"

using namespace strider;

static double quat_distance(const Quat& a, const Quat& b) { return 1.0 - std::abs(glm::dot(glm::normalize(a), glm::normalize(b))); }

TEST(Math, EulerRoundTripAllOrders) {
  const char* orders[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
  for (const char* order : orders) {
    for (Vec3 r : {Vec3(0.3, -0.7, 1.2), Vec3(-2.0, 0.4, -0.1), Vec3(0.0, 1.3, 2.9)}) {
      Quat q = euler_to_quat(order, r);
      Vec3 back = quat_to_euler(order, q);
      EXPECT_LT(quat_distance(q, euler_to_quat(order, back)), 1e-12) << order;
      EXPECT_NEAR(back.y, r.y, 1e-9) << order;  // the middle angle is unique within (-pi/2, pi/2)
    }
  }
}

namespace {
// The three axis rotations written out as matrices (right-handed, acting
// on column vectors), independent of axis_rotation and of glm's quaternions.
Vec3 rotate_x(double a, Vec3 v) { return {v.x, std::cos(a) * v.y - std::sin(a) * v.z, std::sin(a) * v.y + std::cos(a) * v.z}; }
Vec3 rotate_y(double a, Vec3 v) { return {std::cos(a) * v.x + std::sin(a) * v.z, v.y, -std::sin(a) * v.x + std::cos(a) * v.z}; }
Vec3 rotate_z(double a, Vec3 v) { return {std::cos(a) * v.x - std::sin(a) * v.y, std::sin(a) * v.x + std::cos(a) * v.y, v.z}; }
}  // namespace

TEST(Math, EulerOrderIsIntrinsic) {
  // BVH's "Zrotation Yrotation Xrotation" with angles (a, b, c) is
  // Rz(a)·Ry(b)·Rx(c): rotations about the axes as each previous one left
  // them (intrinsic), so the last-named axis acts on a vector first.
  // Quarter turns give answers one can check on a hand: ZYX (90°, 90°, 0)
  // takes x to -z (Ry first: x to -z, then Rz leaves -z alone), where the
  // extrinsic reading Ry·Rz would take x to y.
  const double q = kPi / 2;
  auto near = [](Vec3 a, Vec3 b) { return glm::length(a - b) < 1e-12; };
  EXPECT_TRUE(near(euler_to_quat("ZYX", Vec3(q, q, 0)) * Vec3(1, 0, 0), Vec3(0, 0, -1)));
  EXPECT_TRUE(near(euler_to_quat("ZYX", Vec3(q, q, 0)) * Vec3(0, 1, 0), Vec3(-1, 0, 0)));
  EXPECT_TRUE(near(euler_to_quat("ZYX", Vec3(0, q, q)) * Vec3(0, 1, 0), Vec3(1, 0, 0)));  // extrinsic: (0, 0, 1)
  EXPECT_TRUE(near(euler_to_quat("XYZ", Vec3(q, 0, q)) * Vec3(1, 0, 0), Vec3(0, 0, 1)));  // Rz: x to y, then Rx: y to z
  // Any angles and every order: the product of the written-out matrices.
  const Vec3 angles(0.5, 0.2, -0.3);
  for (const char* order : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"}) {
    auto axis = [&](char c, double a, Vec3 v) { return c == 'X' ? rotate_x(a, v) : c == 'Y' ? rotate_y(a, v) : rotate_z(a, v); };
    for (Vec3 v : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(0.3, -1.1, 0.7)}) {
      const Vec3 want = axis(order[0], angles[0], axis(order[1], angles[1], axis(order[2], angles[2], v)));
      EXPECT_LT(glm::length(euler_to_quat(order, angles) * v - want), 1e-12) << order;
    }
  }
}

TEST(Math, YawTurnsForwardTowardLeft) {
  // Characters face +Z with their left at +X: a positive yaw turns left.
  Vec3 f = yaw_rotation(kPi / 2) * Vec3(0, 0, 1);
  EXPECT_NEAR(f.x, 1, 1e-12);
  EXPECT_NEAR(heading_of(f), kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-12);
}

TEST(Math, RotationBetween) {
  Vec3 a = glm::normalize(Vec3(1, 2, 3)), b = glm::normalize(Vec3(-2, 0.5, 1));
  Vec3 r = rotation_between(a, b) * a;
  EXPECT_LT(glm::length(r - b), 1e-12);
  EXPECT_LT(glm::length(rotation_between(a, -a) * a + a), 1e-12);
}

TEST(Text, StrictNumbers) {
  EXPECT_EQ(parse_double("1e-016", {}), 1e-16);
  EXPECT_EQ(parse_double("+2.5", {}), 2.5);
  EXPECT_THROW(parse_double("nan", {"f.bvh", 3}), InputError);
  EXPECT_THROW(parse_double("inf", {}), InputError);
  EXPECT_THROW(parse_double("1.0x", {}), InputError);
  try {
    parse_double("abc", {"f.bvh", 12, "OFFSET"});
    FAIL() << "'abc' parsed as a number";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "f.bvh:12: OFFSET: expected a number, found 'abc'");
  }
}

namespace strider {

// --size for render, view and batch (issue 17: "320x180x2" was accepted).
TEST(Text, ImageSizesAreTwoWholeNumbersInRange) {
  int w = 0, h = 0;
  parse_image_size("320x180", {}, w, h);
  EXPECT_EQ(w, 320);
  EXPECT_EQ(h, 180);
  parse_image_size("16X8192", {}, w, h);
  EXPECT_EQ(h, 8192);
  for (const char* bad : {"320x180x2", "320x", "x180", "320*180", "320 x 180", "15x100", "100x9000", "1e3x100", ""})
    EXPECT_THROW(parse_image_size(bad, {"", 0, "--size"}, w, h), InputError) << bad;
  try {
    parse_image_size("320x180x2", {"", 0, "--size"}, w, h);
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--size: expected WIDTHxHEIGHT between 16x16 and 8192x8192, found '320x180x2'");
  }
}

}  // namespace strider

// Error messages quote file bytes: they must not drive the terminal.
TEST(Text, PrintableEscapesControlBytesAndCutsLongMessages) {
  EXPECT_EQ(printable("plain: 1.5 m/s"), "plain: 1.5 m/s");
  EXPECT_EQ(printable("a\nb\tc\rd"), "a\\nb\\tc\\rd");
  EXPECT_EQ(printable(std::string("red \x1b[31m!")), "red \\x1b[31m!");
  EXPECT_EQ(printable(std::string("nul \0 byte", 10)), "nul \\x00 byte");
  EXPECT_EQ(printable("\xff\xfe"), "\\xff\\xfe") << "not UTF-8";
  EXPECT_EQ(printable("30°, Δt"), "30°, Δt") << "UTF-8 text stays readable";
  EXPECT_EQ(printable("\xc2\x9b"), "\\xc2\\x9b") << "a C1 control (CSI) in UTF-8 is escaped";
  const std::string huge(2'000'000, 'x');
  const std::string cut = printable(huge);
  EXPECT_LE(cut.size(), 305u);
  EXPECT_EQ(cut.substr(cut.size() - 3), "...");
}
