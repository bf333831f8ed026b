// AMASS motions: a file the test writes in AMASS's layout (Z up, 120 fps,
// SMPL+H's 156 pose values) comes back as 60 fps Y-up poses whose joints are
// the body's own joints for those poses, and as a clip `strider view` takes.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "body/amass.h"
#include "body/fit.h"
#include "body/neutral_body.h"
#include "core/error.h"
#include "core/npz.h"
#include "test_support.h"

using namespace strider;

namespace {
const BodyModel& neutral() {
  static const BodyModel b = generate_neutral_body();
  return b;
}

// Pose of source frame f (120 fps): the hips swing, the body walks along +Y (AMASS's forward in Z up).
BodyPose yup_pose(double t) {
  BodyPose p;
  p.rotations[kLHipS] = Eigen::AngleAxisd(-0.5 * std::sin(6 * t), Eigen::Vector3d::UnitX()).toRotationMatrix();
  p.rotations[kRKneeS] = Eigen::AngleAxisd(0.6 + 0.3 * std::sin(6 * t), Eigen::Vector3d::UnitX()).toRotationMatrix();
  p.rotations[kLElbowS] = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY()).toRotationMatrix();
  p.rotations[kPelvis] = Eigen::AngleAxisd(0.3 * t, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return p;
}

void write_amass(const std::filesystem::path& path, int frames) {
  const Eigen::Matrix3d C = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();  // Z up → Y up
  std::vector<double> poses(size_t(frames) * 156, 0.0), trans(size_t(frames) * 3);
  for (int f = 0; f < frames; ++f) {
    BodyPose p = yup_pose(f / 120.0);
    p.rotations[kPelvis] = C.transpose() * p.rotations[kPelvis];  // back into AMASS's Z-up world
    for (int j = 0; j < 22; ++j) {
      Eigen::AngleAxisd aa(p.rotations[size_t(j)]);
      Eigen::Vector3d v = aa.axis() * aa.angle();
      for (int c = 0; c < 3; ++c) poses[size_t(f) * 156 + size_t(j) * 3 + size_t(c)] = v[c];
    }
    Eigen::Vector3d t(0.1, 1.2 * f / 120.0, 0.0);  // Z up: forward along y, height along z
    for (int c = 0; c < 3; ++c) trans[size_t(f) * 3 + size_t(c)] = t[c];
  }
  NpzArchive z;
  z["poses"] = npy_float64(poses, {size_t(frames), 156});
  z["trans"] = npy_float64(trans, {size_t(frames), 3});
  z["betas"] = npy_float64(std::vector<double>(16, 0.0), {16});
  z["mocap_framerate"] = npy_scalar(120);
  write_npz(path, z, true);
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

TEST(Amass, StriderViewTakesAnAmassFile) {
  test::ScratchDir dir;
  write_amass(dir / "walk_poses.npz", 121);
  std::string out;
  ASSERT_EQ(test::run_strider("features -q " + (dir / "walk_poses.npz").string() + " -o " + (dir / "f.npz").string(), &out), 0) << out;
  NpzArchive f = read_npz(dir / "f.npz");
  EXPECT_EQ(f.at("joints").shape, (std::vector<size_t>{61, 21, 3}));
}
