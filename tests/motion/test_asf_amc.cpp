#include <gtest/gtest.h>

#include "core/error.h"
#include "core/option_label.h"
#include "motion/asf_amc.h"
#include "test_support.h"

using namespace strider;

namespace {

const char* kAsf = R"(# test skeleton
:version 1.10
:name test
:units
  mass 1.0
  length 0.45
  angle deg
:root
   order TX TY TZ RX RY RZ
   axis XYZ
   position 0 0 0
   orientation 0 0 0
:bonedata
  begin
     id 1
     name lfemur
     direction 0 -1 0
     length 10
     axis 0 0 0 XYZ
    dof rx ry rz
    limits (-160.0 20.0)
           (-70.0 70.0)
           (-60.0 70.0)
  end
  begin
     id 2
     name ltibia
     direction 0 -1 0
     length 8
     axis 0 0 0 XYZ
    dof rx
    limits (-10.0 170.0)
  end
  begin
     id 3
     name arm
     direction 0 0 1
     length 5
     axis 0 0 90 XYZ
    dof rx
  end
:hierarchy
  begin
    root lfemur arm
    lfemur ltibia
  end
)";

const char* kAmc =
    ":FULLY-SPECIFIED\r\n:DEGREES\r\n1\r\nroot 0 20 0 0 0 0\r\nlfemur 90 0 0\r\nltibia 0\r\narm 0\r\n"
    "2\r\nroot 1 20 0 0 90 0\r\nlfemur 0 0 0\r\nltibia 90\r\narm 90\r\n";

const double kM = 0.0254 / 0.45;

void expect_vec(const Vec3& a, const Vec3& b, const char* what) {
  EXPECT_LT(glm::length(a - b), 1e-9) << what << ": got (" << a.x << ", " << a.y << ", " << a.z << ")";
}

Vec3 end_of(const Clip& c, int f, int j) {
  std::vector<Vec3> pos;
  std::vector<Quat> g;
  forward_kinematics(c, f, pos, &g);
  return pos[j] + g[j] * c.skeleton.end_sites[j];
}

}  // namespace

TEST(AsfAmc, ParsesSkeleton) {
  test::ScratchDir dir;
  AsfSkeleton asf = read_asf(dir.write("07.asf", kAsf));
  ASSERT_EQ(asf.bones.size(), 3u);
  EXPECT_NEAR(asf.metres_per_unit(), kM, 1e-12);
  EXPECT_EQ(asf.bones[0].dofs, (std::vector<std::string>{"rx", "ry", "rz"}));
  ASSERT_EQ(asf.bones[0].limits.size(), 3u);
  EXPECT_EQ(asf.bones[0].limits[2][1], 70.0);
  EXPECT_EQ(asf.bones[1].parent, "lfemur");
}

TEST(AsfAmc, ForwardKinematicsMatchesHandComputation) {
  test::ScratchDir dir;
  AsfSkeleton asf = read_asf(dir.write("07.asf", kAsf));
  Clip c = read_amc(dir.write("07_01.amc", kAmc), asf, 120);
  ASSERT_EQ(c.frames(), 2);
  EXPECT_EQ(c.fps, 120);
  std::vector<Vec3> p;
  int femur = c.skeleton.find("lfemur"), tibia = c.skeleton.find("ltibia"), arm = c.skeleton.find("arm");
  // Frame 1: the femur swings forward 90 degrees about x: (0,-1,0) -> (0,0,-1).
  forward_kinematics(c, 0, p);
  expect_vec(p[femur], Vec3(0, 20, 0) * kM, "femur start");
  expect_vec(p[tibia], Vec3(0, 20, -10) * kM, "knee");
  expect_vec(end_of(c, 0, tibia), Vec3(0, 20, -18) * kM, "ankle");
  // Frame 2: root yawed 90 about y, knee bent 90 about x.
  forward_kinematics(c, 1, p);
  expect_vec(p[tibia], Vec3(1, 10, 0) * kM, "knee");
  expect_vec(end_of(c, 1, tibia), Vec3(-7, 10, 0) * kM, "ankle");
  // The arm's axis (0 0 90) turns its rx DOF into a rotation about world y:
  // (0,0,1) -> (1,0,0), then the root's yaw takes it to (0,0,-1).
  expect_vec(end_of(c, 1, arm) - p[arm], Vec3(0, 0, -5) * kM, "arm tip");
}

TEST(AsfAmc, RadiansAndDefaultRate) {
  test::ScratchDir dir;
  std::string asf_text = kAsf;
  asf_text.replace(asf_text.find("angle deg"), 9, "angle rad");
  AsfSkeleton asf = read_asf(dir.write("07.asf", asf_text));
  std::string amc = ":RADIANS\n1\nroot 0 20 0 0 0 0\nlfemur 1.5707963267948966 0 0\nltibia 0\narm 0\n";
  Clip c = read_amc(dir.write("07_02.amc", amc), asf);
  EXPECT_EQ(c.fps, 120);
  std::vector<Vec3> p;
  forward_kinematics(c, 0, p);
  expect_vec(p[c.skeleton.find("ltibia")], Vec3(0, 20, -10) * kM, "knee");
}

TEST(AsfAmc, RootChannelOrderFromTheAsf) {
  // Rotations first, then translations, with the root's axis rotated: the
  // same motion as the standard order once the values are permuted.
  test::ScratchDir dir;
  std::string asf_text = kAsf;
  asf_text.replace(asf_text.find("order TX TY TZ RX RY RZ"), 23, "order RY RX RZ TX TY TZ");
  AsfSkeleton asf = read_asf(dir.write("07.asf", asf_text));
  EXPECT_EQ(asf.root_order, (std::vector<std::string>{"RY", "RX", "RZ", "TX", "TY", "TZ"}));
  Clip c = read_amc(dir.write("07_04.amc", "1\nroot 90 0 0 1 20 0\nlfemur 0 0 0\nltibia 90\narm 90\n"), asf);
  std::vector<Vec3> p;
  forward_kinematics(c, 0, p);
  expect_vec(p[c.skeleton.find("ltibia")], Vec3(1, 10, 0) * kM, "knee");
  expect_vec(end_of(c, 0, c.skeleton.find("ltibia")), Vec3(-7, 10, 0) * kM, "ankle");
}

TEST(AsfAmc, BadInputNamesFileAndLine) {
  test::ScratchDir dir;
  AsfSkeleton asf = read_asf(dir.write("07.asf", kAsf));
  struct Case {
    std::string text, expect;
  } cases[] = {
      {"1\nroot 0 20 0 0 0 0\nlfemur 90 0\nltibia 0\narm 0\n", "07_03.amc:3: lfemur: expected 3 values, found 2"},
      {"1\nroot 0 20 0 0 0 0\nlfemur 90 nan 0\nltibia 0\narm 0\n", "07_03.amc:3: lfemur: expected a finite number"},
      {"1\nroot 0 20 0 0 0 0\nlfemur 90 0 0\nltibia 0\n", "lacks bone 'arm'"},
      {"1\nroot 0 20 0 0 0 0\nlfemur 1 2 3\nltibia 0\narm 0\nrfoot 1\n", "07_03.amc:6: rfoot: bone is not in the skeleton"},
      {"1\nroot 0 20 0 0 0 0\nlfemur 1 2 3\nltibia 0\narm 0\n3\n", "07_03.amc:6: frame number: expected frame 2, found 3"},
      {"", "no frames"},
  };
  for (const Case& c : cases) {
    try {
      read_amc(dir.write("07_03.amc", c.text), asf);
      ADD_FAILURE() << "expected an error containing: " << c.expect;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << e.what();
    }
  }
}

// An axis order names X, Y and Z once each: a nine-letter order would be read
// past its three angles (issue 13: it was aliased onto a 3-vector).
TEST(AsfAmc, AxisOrdersAreThreeDistinctAxes) {
  test::ScratchDir dir;
  const std::string text = kAsf;
  for (const char* bad : {"XYZXYZXYZ", "XXY", "XY", "XYW"}) {
    std::string edited = text;
    edited.replace(edited.find("axis 0 0 0 XYZ"), 14, std::string("axis 0 0 0 ") + bad);
    try {
      read_asf(dir.write("07.asf", edited));
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("07.asf:19: axis: expected an axis order of X, Y and Z"), std::string::npos) << e.what();
    }
  }
  std::string root = text;
  root.replace(root.find("axis XYZ"), 8, "axis 0");
  try {
    read_asf(dir.write("07.asf", root));
    ADD_FAILURE() << "a root axis order '0' was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("07.asf:10: root axis:"), std::string::npos) << e.what();
  }
}

TEST(AsfAmc, FindsTheSubjectSkeleton) {
  test::ScratchDir dir;
  dir.write("16.asf", kAsf);
  EXPECT_EQ(asf_for_amc(dir / "16_15.amc"), dir / "16.asf");
  try {
    asf_for_amc(dir / "35_01.amc");
    FAIL();
  } catch (const InputError& e) {
    std::string msg = e.what();
    EXPECT_NE(msg.find("35.asf"), std::string::npos) << msg;
    EXPECT_NE(msg.find("09.asf"), std::string::npos) << "must point subject 35 at 09.asf: " << msg;
    EXPECT_NE(msg.find("motion.skeleton"), std::string::npos) << "names the option to set: " << msg;
  }
  // The CLI labels the option with its flag (tools/cli_flags.cpp); the hint then names it.
  set_option_label("motion.skeleton", "--skeleton");
  try {
    asf_for_amc(dir / "35_01.amc");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--skeleton " + (dir / "09.asf").string()), std::string::npos) << e.what();
  }
  set_option_label("motion.skeleton", "motion.skeleton");
}
