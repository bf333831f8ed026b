// AMASS motions: a file the test writes in AMASS's layout (Z up, 120 fps,
// SMPL+H's 156 pose values) comes back as 60 fps Y-up poses whose joints are
// the body's own joints for those poses, and as a clip `strider view` takes.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "amass_fixture.h"
#include "body/amass.h"
#include "body/fit.h"
#include "body/neutral_body.h"
#include "core/error.h"
#include "core/npz.h"
#include "test_support.h"

using namespace strider;
using strider::test::write_amass;
using strider::test::yup_pose;

namespace {
const BodyModel& neutral() {
  static const BodyModel b = generate_neutral_body();
  return b;
}

}  // namespace

TEST(Amass, ReadsPosesAt60FpsYUpAndTheirJoints) {
  test::ScratchDir dir;
  write_amass(dir / "walk_poses.npz", 241);  // 2 s at 120 fps
  ASSERT_TRUE(is_amass_npz(dir / "walk_poses.npz"));
  const BodyModel& b = neutral();
  AmassMotion a = read_amass(dir / "walk_poses.npz", b);
  EXPECT_DOUBLE_EQ(a.source_fps, 120);
  ASSERT_EQ(a.poses.size(), 121u) << "2 s at 60 fps";
  // Frame 30 at 60 fps is source frame 60: the same pose, now Y up.
  BodyPose want = yup_pose(60 / 120.0);
  for (int j = 0; j < 22; ++j) EXPECT_LT((a.poses[30].rotations[size_t(j)] - want.rotations[size_t(j)]).norm(), 1e-9) << j;
  JointMotion m = amass_joints(b, a, "walk");
  ASSERT_EQ(m.frames(), 121);
  // Y up: the body stands (head above pelvis), walks forward along −Z (AMASS's +y), starts at x 0.1.
  EXPECT_GT(m.at(30, kHead).y - m.at(30, kHips).y, 0.4);
  double dz = m.at(120, kHips).z - m.at(0, kHips).z;
  EXPECT_NEAR(dz, -1.2 * 2.0, 1e-6) << "AMASS +y is strider's −z";
  EXPECT_NEAR(m.at(0, kHips).x - b.j_regressor.row(0).dot(b.v_template.col(0)), 0.1, 1e-9);
  // The body fits its own joints back.
  BodyFit fit = fit_body(b, m);
  EXPECT_LT(fit.mean_error_m, 0.002);
}

TEST(Amass, BadFilesNameTheKey) {
  test::ScratchDir dir;
  NpzArchive z;
  z["poses"] = npy_float64(std::vector<double>(10 * 50, 0.0), {10, 50});
  z["trans"] = npy_float64(std::vector<double>(30, 0.0), {10, 3});
  z["mocap_framerate"] = npy_scalar(60);
  write_npz(dir / "bad.npz", z);
  try {
    read_amass(dir / "bad.npz", neutral());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.npz: poses: expected shape (N, 72), (N, 156) or (N, 165)"), std::string::npos) << e.what();
  }
}

// The CLI reads AMASS wherever it reads a clip: features and view (issue 16:
// the test was named after view and ran only features).
TEST(Amass, StriderFeaturesAndViewTakeAnAmassFile) {
  test::ScratchDir dir;
  write_amass(dir / "walk_poses.npz", 121);
  std::string out;
  ASSERT_EQ(test::run_strider("features -q " + (dir / "walk_poses.npz").string() + " -o " + (dir / "f.npz").string(), &out), 0) << out;
  NpzArchive f = read_npz(dir / "f.npz");
  EXPECT_EQ(f.at("joints").shape, (std::vector<size_t>{61, 21, 3}));
  ASSERT_EQ(
      test::run_strider(
          "view -q " + (dir / "walk_poses.npz").string() + " --strip-only --strip 2 --size 64x48 --spp 1 -o " + (dir / "v").string(), &out),
      0)
      << out;
  EXPECT_TRUE(std::filesystem::exists(dir / "v" / "strip.png"));
}
