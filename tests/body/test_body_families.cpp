// SMPL+H and SMPL-X bodies (body/body_layouts.h): read and written, posed
// from an AMASS file with their own shape and hands, fitted as the SMPL body
// inside them, exported to glTF.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "body/amass.h"
#include "body/fit.h"
#include "body/smpl_core.h"
#include "compose/gltf_export.h"
#include "core/error.h"
#include "core/log.h"
#include "core/npz.h"
#include "motion/load.h"
#include "smplh_fixture.h"
#include "test_support.h"

namespace strider {
namespace {

const BodyModel& smplh() {
  static const BodyModel b = test::make_family_body(BodyFamily::SmplH, true);
  return b;
}

Eigen::Vector3d axis_angle_of(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

// An AMASS SMPL+H file: 120 fps, Z up, a walk with bending fingers, 16 betas.
NpzArchive smplh_file(int frames, const std::vector<double>& betas) {
  std::vector<double> poses(size_t(frames) * 156, 0.0), trans(size_t(frames) * 3);
  for (int f = 0; f < frames; ++f) {
    const double t = f / 120.0;
    auto set = [&](int j, const Eigen::Vector3d& w) {
      for (int c = 0; c < 3; ++c) poses[size_t(f) * 156 + size_t(j) * 3 + size_t(c)] = w[c];
    };
    set(0, Eigen::Vector3d(M_PI / 2, 0, 0));  // standing in Z up
    set(kLKneeS, Eigen::Vector3d(0.4 + 0.3 * std::sin(6 * t), 0, 0));
    for (int j = 22; j < 52; ++j) set(j, Eigen::Vector3d(0, 0, 0.2 + 0.01 * j + 0.3 * std::sin(4 * t)));
    trans[size_t(f) * 3 + 1] = 1.1 * t;
    trans[size_t(f) * 3 + 2] = 0.05;
  }
  NpzArchive z;
  z["poses"] = npy_float64(poses, {size_t(frames), 156});
  z["trans"] = npy_float64(trans, {size_t(frames), 3});
  z["betas"] = npy_float64(betas, {betas.size()});
  z["mocap_framerate"] = npy_scalar(120);
  return z;
}

std::vector<double> some_betas(size_t n) {
  std::vector<double> b(n);
  for (size_t k = 0; k < n; ++k) b[k] = 0.8 * std::sin(1.7 * double(k) + 0.4);
  return b;
}

}  // namespace

TEST(BodyFamilies, LayoutsNameTheirJointsAndHandStandIns) {
  const BodyLayout &h = body_layout(BodyFamily::SmplH), &x = body_layout(BodyFamily::SmplX);
  EXPECT_EQ(body_layout(BodyFamily::Smpl).joints(), 24);
  EXPECT_EQ(h.joints(), 52);
  EXPECT_EQ(x.joints(), 55);
  EXPECT_EQ(h.names[size_t(h.hand[0])], "l_middle1");
  EXPECT_EQ(h.names[size_t(h.hand[1])], "r_middle1");
  EXPECT_EQ(h.hand[0], 25) << "SMPL+H's order: index, middle, pinky, ring, thumb";
  EXPECT_EQ(x.hand[0], 28);
  EXPECT_EQ(x.names[22], "jaw");
  EXPECT_EQ(h.parents[22], 20) << "a finger's first joint hangs from the wrist";
  EXPECT_EQ(h.parents[23], 22);
  EXPECT_EQ(x.parents[23], 15) << "the eyes hang from the head";
  // The hands carry across by name: SMPL-X's l_thumb3 is SMPL+H's.
  const std::vector<int> m = joints_by_name(x.names, h);
  EXPECT_EQ(m[51], 54);
  EXPECT_EQ(m[0], 0);
}

TEST(BodyFamilies, ReadAndWrittenBackWithTheirLayout) {
  test::ScratchDir dir;
  write_body_npz(dir / "smplh.npz", smplh(), false);  // uncompressed: its correctives are 76 MB
  const BodyModel b = read_body_npz(dir / "smplh.npz");
  EXPECT_EQ(b.family, BodyFamily::SmplH);
  EXPECT_EQ(b.joints(), 52);
  EXPECT_EQ(b.shapes(), 16);
  EXPECT_EQ(b.posedirs.cols(), 9 * 51);
  EXPECT_EQ(b.parents, smplh().parents);

  // SMPL-X keeps its expressions after its shapes: 10 + 10 here, only the shapes read.
  write_body_npz(dir / "smplx.npz", test::make_family_body(BodyFamily::SmplX));
  const BodyModel x = read_body_npz(dir / "smplx.npz");
  EXPECT_EQ(x.family, BodyFamily::SmplX);
  EXPECT_EQ(x.shapes(), 10);

  // A kintree that is not the layout's is named, with the joint and what was expected.
  BodyModel wrong = smplh();
  wrong.parents[30] = 20;
  write_body_npz(dir / "wrong.npz", wrong);
  const std::string e = test::input_error_of([&] { read_body_npz(dir / "wrong.npz"); });
  EXPECT_NE(e.find("kintree_table: joint 30 (l_pinky3) has parent 20, SMPL+H's is 29"), std::string::npos) << e;
  NpzArchive z = read_npz(dir / "smplh.npz");
  z["kintree_table"] = npy_int32(std::vector<int32_t>(2 * 30, 0), {2, 30});
  write_npz(dir / "thirty.npz", z);
  const std::string e30 = test::input_error_of([&] { read_body_npz(dir / "thirty.npz"); });
  EXPECT_NE(e30.find("expected shape (2, J) with J = 24 (SMPL), 52 (SMPL+H) or 55 (SMPL-X)"), std::string::npos) << e30;
}

// An AMASS SMPL+H file on the SMPL+H body keeps its shape and its fingers,
// and its root lands where SMPL puts it: C·(J0(β) + trans).
TEST(BodyFamilies, AmassOnItsOwnBodyKeepsShapeAndHands) {
  test::ScratchDir dir;
  const std::vector<double> betas = some_betas(16);
  write_npz(dir / "hands_poses.npz", smplh_file(121, betas));
  const AmassMotion a = read_amass(dir / "hands_poses.npz", smplh());
  ASSERT_EQ(a.poses.size(), 61u);
  EXPECT_EQ(amass_betas_for(smplh(), a), betas);
  const NpzArchive z = smplh_file(121, betas);
  const std::vector<double> p = z.at("poses").to_doubles("poses");
  // 60 fps frame 10 is source frame 20: the file's finger rotations, exactly.
  for (int j : {22, 30, 51}) {
    const Eigen::Vector3d want(p[20 * 156 + size_t(j) * 3], p[20 * 156 + size_t(j) * 3 + 1], p[20 * 156 + size_t(j) * 3 + 2]);
    EXPECT_LT((axis_angle_of(a.poses[10].rotations[size_t(j)]) - want).norm(), 1e-9) << j;
  }
  const Eigen::Matrix3d C = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const BodyShape s = shape_body(smplh(), betas);
  PosedBody posed;
  pose_joints(smplh(), s, a.poses[10], posed);
  const Eigen::Vector3d trans(0, 1.1 * 20 / 120.0, 0.05);
  EXPECT_LT((posed.joints[0] - C * (s.joints[0] + trans)).norm(), 1e-9);
  // The fingers bend the mesh: the same frame with the hands at rest differs
  // on the hands only (on a body without the made-up correctives, which
  // would spread a finger's bend over the whole body).
  const BodyModel plain = test::make_family_body(BodyFamily::SmplH);
  BodyPose flat = a.poses[10];
  for (int j = 22; j < 52; ++j) flat.rotations[size_t(j)] = Eigen::Matrix3d::Identity();
  PosedBody bent, rest;
  pose_body(plain, s, a.poses[10], bent);
  pose_body(plain, s, flat, rest);
  int moved = 0, moved_off_hands = 0;
  for (int v = 0; v < plain.vertices(); ++v) {
    const double hands = plain.weights.row(v).segment(22, 30).sum();
    if ((bent.vertices.row(v) - rest.vertices.row(v)).norm() > 1e-4) (hands > 0 ? moved : moved_off_hands) += 1;
  }
  EXPECT_GT(moved, 20);
  EXPECT_EQ(moved_off_hands, 0);

  // On strider's own body the same file's betas are another shape space's
  // (not applied) and its fingers have nowhere to go; the body joints are the file's.
  const BodyModel n = generate_neutral_body();
  const AmassMotion on_neutral = read_amass(dir / "hands_poses.npz", n);
  EXPECT_EQ(amass_betas_for(n, on_neutral), std::vector<double>(size_t(n.shapes()), 0.0));
  ASSERT_EQ(on_neutral.poses[10].rotations.size(), 24u);
  for (int j = 0; j < 22; ++j)
    EXPECT_LT((on_neutral.poses[10].rotations[size_t(j)] - a.poses[10].rotations[size_t(j)]).norm(), 1e-12) << j;
  EXPECT_LT((on_neutral.poses[10].rotations[kLHand] - Eigen::Matrix3d::Identity()).norm(), 1e-12);
}

// The split layouts name their parts: AMASS's pose_hand makes a file
// SMPL+H; smplx's PCA hand coefficients are left out with a warning.
TEST(BodyFamilies, SplitFilesCarryHandsJawAndEyes) {
  test::ScratchDir dir;
  const NpzArchive whole = smplh_file(61, some_betas(16));
  const std::vector<double> p = whole.at("poses").to_doubles("poses");
  auto cols = [&](size_t from, size_t count) {
    std::vector<double> out;
    for (size_t f = 0; f < 61; ++f) out.insert(out.end(), p.begin() + long(f * 156 + from), p.begin() + long(f * 156 + from + count));
    return npy_float64(out, {61, count});
  };
  NpzArchive split = whole;
  split.erase("poses");
  split["root_orient"] = cols(0, 3);
  split["pose_body"] = cols(3, 63);
  split["pose_hand"] = cols(66, 90);
  write_npz(dir / "whole_poses.npz", whole);
  write_npz(dir / "split_poses.npz", split);
  const AmassMotion a = read_amass(dir / "whole_poses.npz", smplh()), b = read_amass(dir / "split_poses.npz", smplh());
  ASSERT_EQ(a.poses.size(), b.poses.size());
  EXPECT_EQ(b.family, BodyFamily::SmplH);
  for (size_t f = 0; f < a.poses.size(); f += 7)
    for (int j = 0; j < 52; ++j) EXPECT_LT((a.poses[f].rotations[size_t(j)] - b.poses[f].rotations[size_t(j)]).norm(), 1e-12);

  // smplx's names, with a jaw (SMPL-X) and PCA hands (12 values): the jaw
  // lands on a SMPL-X body, the hands are left at rest.
  const BodyModel x = test::make_family_body(BodyFamily::SmplX);
  NpzArchive tool;
  tool["global_orient"] = cols(0, 3);
  tool["body_pose"] = cols(3, 63);
  tool["transl"] = whole.at("trans");
  tool["fps"] = npy_scalar(120);
  tool["jaw_pose"] = npy_float64(std::vector<double>(61 * 3, 0.25), {61, 3});
  tool["left_hand_pose"] = npy_float64(std::vector<double>(61 * 12, 0.1), {61, 12});
  write_npz(dir / "tool.npz", tool);
  const AmassMotion t = read_amass(dir / "tool.npz", x);
  EXPECT_EQ(t.family, BodyFamily::SmplX);
  EXPECT_LT((axis_angle_of(t.poses[3].rotations[22]) - Eigen::Vector3d::Constant(0.25)).norm(), 1e-9) << "the jaw";
  EXPECT_LT((t.poses[3].rotations[size_t(x.layout().hand[0])] - Eigen::Matrix3d::Identity()).norm(), 1e-12) << "PCA hands at rest";
  // A hand part of the wrong length is a located error.
  tool["right_hand_pose"] = npy_float64(std::vector<double>(60 * 45, 0.1), {60, 45});
  write_npz(dir / "short.npz", tool);
  const std::string e = test::input_error_of([&] { read_amass(dir / "short.npz", x); });
  EXPECT_NE(e.find("right_hand_pose: expected shape (N, 45) with N = 61"), std::string::npos) << e;
}

// With its extra joints at rest, the SMPL core skins every vertex as the
// full body does, and a fit of the full body is the core's with them at rest.
TEST(BodyFamilies, TheSmplCoreStandsInForTheFit) {
  const BodyModel core = smpl_core(smplh());
  EXPECT_EQ(core.joints(), 24);
  BodyPose pose;
  for (int j = 0; j < 22; ++j) pose.rotations[size_t(j)] = Eigen::AngleAxisd(0.1 * j, Eigen::Vector3d(1, 0.5 * j, 2).normalized()).toRotationMatrix();
  pose.translation = Eigen::Vector3d(0.3, -0.1, 0.2);
  const std::vector<double> betas = some_betas(16);
  PosedBody a, b;
  pose_body(core, shape_body(core, betas), pose, a);
  pose_body(smplh(), shape_body(smplh(), betas), pose_from_core(smplh(), pose), b);
  EXPECT_LT((a.vertices - b.vertices).cwiseAbs().maxCoeff(), 1e-12);

  JointMotion m = load_motion(test::cmu_dir() / "asfamc" / "16_15.amc");
  m.positions.resize(size_t(40) * kJoints);  // 40 frames are enough
  const BodyFit full = fit_body(smplh(), m), inside = fit_body(core, m);
  ASSERT_EQ(full.poses.size(), inside.poses.size());
  EXPECT_EQ(full.poses[0].rotations.size(), 52u);
  EXPECT_EQ(full.betas, inside.betas);
  for (size_t f = 0; f < full.poses.size(); f += 9) {
    EXPECT_LT((full.poses[f].translation - inside.poses[f].translation).norm(), 1e-12);
    for (int j = 0; j < 22; ++j) EXPECT_LT((full.poses[f].rotations[size_t(j)] - inside.poses[f].rotations[size_t(j)]).norm(), 1e-12);
  }
  EXPECT_LT(full.mean_error_m, 0.03);
}

// strider export with a SMPL+H body: an AMASS file of 156 values a frame that
// reads back exactly, and a glTF skin of its 52 joints.
TEST(BodyFamilies, ExportsTheBodysOwnLayout) {
  test::ScratchDir dir;
  write_npz(dir / "hands_poses.npz", smplh_file(61, some_betas(16)));
  const AmassMotion a = read_amass(dir / "hands_poses.npz", smplh());
  write_amass(dir / "again_poses.npz", smplh(), a.poses, a.betas, 60);
  EXPECT_EQ(read_npz(dir / "again_poses.npz").at("poses").shape, (std::vector<size_t>{a.poses.size(), 156}));
  const AmassMotion back = read_amass(dir / "again_poses.npz", smplh());
  ASSERT_EQ(back.poses.size(), a.poses.size());
  for (size_t f = 0; f < a.poses.size(); f += 5) {
    EXPECT_LT((back.poses[f].translation - a.poses[f].translation).norm(), 1e-9) << f;
    for (int j = 0; j < 52; ++j) EXPECT_LT((back.poses[f].rotations[size_t(j)] - a.poses[f].rotations[size_t(j)]).norm(), 1e-9) << f;
  }
  BodyFit fit;
  fit.betas = amass_betas_for(smplh(), a);
  fit.poses = a.poses;
  const GltfExportInfo info = write_body_glb(dir / "hands.glb", smplh(), fit, 60, "hands");
  EXPECT_EQ(info.joints, 52);
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "hands.glb"));

  // The same through the CLI, as a user with their SMPL+H model runs it.
  write_body_npz(dir / "smplh.npz", test::make_family_body(BodyFamily::SmplH));
  std::string out;
  ASSERT_EQ(test::run_strider("export " + (dir / "hands_poses.npz").string() + " --body " + (dir / "smplh.npz").string() + " -o " +
                                  (dir / "cli.glb").string(),
                              &out),
            0)
      << out;
  EXPECT_NE(out.find("52 joints, 31 frames (0.5 s); posed from the file's SMPL parameters (SMPL+H body, the file's shape)"),
            std::string::npos)
      << out;
  // view poses the body from the file too (a one-subject shot reading it again), not from a fit.
  ASSERT_EQ(test::run_strider("view " + (dir / "hands_poses.npz").string() + " --body-file " + (dir / "smplh.npz").string() +
                                  " --strip-only --size 64x36 --spp 1 -o " + (dir / "view").string(),
                              &out),
            0)
      << out;
  EXPECT_NE(out.find("body posed from the file's SMPL parameters (no fit)"), std::string::npos) << out;
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "view" / "strip.png"));
}

}  // namespace strider
