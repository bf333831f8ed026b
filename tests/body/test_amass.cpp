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
#include "body/neutral_body_once.h"

using namespace strider;
using strider::test::write_amass;
using strider::test::yup_pose;

namespace {

}  // namespace

TEST(Amass, ReadsPosesAt60FpsYUpAndTheirJoints) {
  test::ScratchDir dir;
  write_amass(dir / "walk_poses.npz", 241);  // 2 s at 120 fps
  ASSERT_TRUE(is_amass_npz(dir / "walk_poses.npz"));
  const BodyModel& b = test::neutral_body();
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
    read_amass(dir / "bad.npz", test::neutral_body());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.npz: poses: expected shape (N, 72), (N, 156) or (N, 165)"), std::string::npos) << e.what();
  }
  // Betas shape the body when they are its own: a NaN or an absurd one is refused by name.
  z["poses"] = npy_float64(std::vector<double>(10 * 72, 0.0), {10, 72});
  z["betas"] = npy_float64({0.5, std::nan(""), 0, 0, 0, 0, 0, 0}, {8});
  write_npz(dir / "bad.npz", z);
  EXPECT_NE(test::input_error_of([&] { read_amass(dir / "bad.npz", test::neutral_body()); }).find("bad.npz: betas: expected shape coefficients in [-10, 10]"),
            std::string::npos);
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

// The same motion with its rotations apart: AMASS's SMPL-H/SMPL-X layout
// (root_orient + pose_body + trans, mocap_frame_rate) and SMPL-X fitting
// tools' (global_orient + body_pose + transl) read as the one `poses` array does.
TEST(Amass, RootAndBodyRotationsApartReadAsOnePosesArray) {
  test::ScratchDir dir;
  write_amass(dir / "walk_poses.npz", 61);
  const NpzArchive whole = read_npz(dir / "walk_poses.npz");
  const std::vector<double> poses = whole.at("poses").to_doubles("poses");
  std::vector<double> root, body63, body69;
  for (size_t f = 0; f < 61; ++f) {
    root.insert(root.end(), poses.begin() + long(f * 156), poses.begin() + long(f * 156 + 3));
    body63.insert(body63.end(), poses.begin() + long(f * 156 + 3), poses.begin() + long(f * 156 + 66));
    body69.insert(body69.end(), poses.begin() + long(f * 156 + 3), poses.begin() + long(f * 156 + 66));
    body69.insert(body69.end(), 6, 0.0);  // SMPL's two hand joints
  }
  NpzArchive smplh, smplx;
  smplh["root_orient"] = npy_float64(root, {61, 3});
  smplh["pose_body"] = npy_float64(body63, {61, 63});
  smplh["trans"] = whole.at("trans");
  smplh["mocap_frame_rate"] = npy_scalar(120);
  write_npz(dir / "smplh.npz", smplh);
  smplx["global_orient"] = npy_float64(root, {61, 3});
  smplx["body_pose"] = npy_float64(body69, {61, 69});
  smplx["transl"] = whole.at("trans");
  smplx["fps"] = npy_scalar(120);
  write_npz(dir / "smplx.npz", smplx);
  const BodyModel& b = test::neutral_body();
  const JointMotion want = amass_joints(b, read_amass(dir / "walk_poses.npz", b), "walk");
  for (const char* name : {"smplh.npz", "smplx.npz"}) {
    ASSERT_TRUE(is_amass_npz(dir / name)) << name;
    const JointMotion got = amass_joints(b, read_amass(dir / name, b), name);
    ASSERT_EQ(got.frames(), want.frames()) << name;
    for (int f = 0; f < got.frames(); f += 10)
      for (int j = 0; j < kJoints; ++j) EXPECT_LT(glm::length(got.at(f, j) - want.at(f, j)), 1e-9) << name << " " << f << " " << j;
  }
  smplx.erase("fps");
  write_npz(dir / "no_rate.npz", smplx);
  try {
    read_amass(dir / "no_rate.npz", b);
    ADD_FAILURE() << "a file with no frame rate was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mocap_frame_rate: missing: the frame rate"), std::string::npos) << e.what();
  }
  // --array-fps gives the rate of a file that stores none.
  EXPECT_EQ(read_amass(dir / "no_rate.npz", b, 30).source_fps, 30);
}

// strider's own poses written in AMASS's layout (strider export -o X.npz)
// read back as the same poses, and the file opens where AMASS files do.
TEST(Amass, WrittenPosesReadBackExactly) {
  test::ScratchDir dir;
  const BodyModel& b = test::neutral_body();
  std::vector<BodyPose> poses;
  for (int f = 0; f < 61; ++f) {
    BodyPose p = yup_pose(f / 60.0);
    p.translation = Eigen::Vector3d(0.2, 0.05 * std::sin(f / 9.0), -0.02 * f);
    poses.push_back(p);
  }
  strider::write_amass(dir / "mine_poses.npz", b, poses, {0.5, -0.25}, 60);
  const NpzArchive z = read_npz(dir / "mine_poses.npz");
  EXPECT_EQ(z.at("poses").shape, (std::vector<size_t>{61, 72}));
  EXPECT_EQ(z.at("betas").to_doubles("betas"), (std::vector<double>{0.5, -0.25}));
  const AmassMotion a = read_amass(dir / "mine_poses.npz", b);
  ASSERT_EQ(a.poses.size(), poses.size());
  for (size_t f = 0; f < poses.size(); f += 5) {
    EXPECT_LT((a.poses[f].translation - poses[f].translation).norm(), 1e-9) << f;
    for (int j = 0; j < kSmplJoints; ++j) EXPECT_LT((a.poses[f].rotations[size_t(j)] - poses[f].rotations[size_t(j)]).norm(), 1e-9) << f;
  }
  // Z up in the file: the standing body's root rises along the file's z.
  const std::vector<double> root = z.at("poses").to_doubles("poses");
  const Eigen::Matrix3d r0 = Eigen::AngleAxisd(Eigen::Vector3d(root[0], root[1], root[2]).norm(),
                                               Eigen::Vector3d(root[0], root[1], root[2]).normalized()).toRotationMatrix();
  EXPECT_GT((r0 * Eigen::Vector3d::UnitY()).z(), 0.9);

  // Two betas for a body of eight shape directions are another body's: not applied.
  EXPECT_EQ(amass_betas_for(b, a), std::vector<double>(size_t(b.shapes()), 0.0));
  // As many as the body has are its own: the joints come from that shape.
  std::vector<double> own(size_t(b.shapes()), 0.0);
  own[0] = 1.5;
  strider::write_amass(dir / "shaped_poses.npz", b, poses, own, 60);
  const AmassMotion shaped = read_amass(dir / "shaped_poses.npz", b);
  EXPECT_EQ(amass_betas_for(b, shaped), own);
  const JointMotion plain = amass_joints(b, a, "plain"), tall = amass_joints(b, shaped, "tall");
  EXPECT_GT(glm::length(tall.at(0, kHead) - plain.at(0, kHead)), 0.01) << "the file's shape is applied";
  PosedBody posed;
  pose_joints(b, shape_body(b, own), poses[0], posed);
  EXPECT_LT(glm::length(tall.at(0, kLKnee) - Vec3(posed.joints[kLKneeS].x(), posed.joints[kLKneeS].y(), posed.joints[kLKneeS].z())), 1e-9);

  std::string out;
  ASSERT_EQ(test::run_strider("export " + (dir / "mine_poses.npz").string() + " -o " + (dir / "again_poses.npz").string(), &out), 0) << out;
  EXPECT_NE(out.find("SMPL parameters in AMASS's layout, (61, 72) poses at 60 fps, Z up; posed from the file's SMPL parameters"),
            std::string::npos)
      << out;
  EXPECT_TRUE(is_amass_npz(dir / "again_poses.npz"));
  // SMPL parameters are not refit: exporting the file again gives its own poses.
  const std::vector<double> in = read_npz(dir / "mine_poses.npz").at("poses").to_doubles("in"),
                            again = read_npz(dir / "again_poses.npz").at("poses").to_doubles("again");
  ASSERT_EQ(in.size(), again.size());
  for (size_t i = 0; i < in.size(); ++i) ASSERT_NEAR(in[i], again[i], 1e-9) << i;
}
