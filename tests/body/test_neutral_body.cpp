// strider's generated body: a closed adult-sized mesh on the floor, blend
// weights that stay on their own side, a regressor that reproduces the
// joints, shapes that do what their names say, and a generator that
// rebuilds the shipped file.
#include <gtest/gtest.h>

#include "body/neutral_body.h"
#include "body/skinning.h"
#include "body/surface_mesh.h"
#include "core/files.h"
#include "test_support.h"
#include "body/neutral_body_once.h"

using namespace strider;

namespace {
double stature(const MatrixXdR& v) { return v.col(1).maxCoeff() - v.col(1).minCoeff(); }
}  // namespace

TEST(NeutralBody, IsAClosedAdultSizedMeshOnTheFloor) {
  const BodyModel& b = test::neutral_body();
  EXPECT_GT(b.vertices(), 3000);
  EXPECT_LE(b.vertices(), 10000);
  TriangleMesh m{b.v_template, b.faces};
  EXPECT_TRUE(is_watertight(m));
  double volume = signed_volume(m);
  EXPECT_GT(volume, 0.045) << "m³: an adult of 45-90 kg";
  EXPECT_LT(volume, 0.09);
  EXPECT_NEAR(stature(b.v_template), 1.70, 0.01);
  EXPECT_NEAR(b.v_template.col(1).minCoeff(), 0.0, 1e-12) << "soles on y = 0";
  EXPECT_EQ(b.shapes(), 8);
  EXPECT_EQ(b.shape_names.front(), "height");
}

TEST(NeutralBody, WeightsAreConvexSparseAndStayOnTheirSide) {
  const BodyModel& b = test::neutral_body();
  const std::vector<int> right = {kRHipS, kRKneeS, kRAnkleS, kRFoot, kRCollar, kRShoulderS, kRElbowS, kRWristS, kRHand};
  for (int v = 0; v < b.vertices(); ++v) {
    ASSERT_NEAR(b.weights.row(v).sum(), 1.0, 1e-12);
    ASSERT_GE(b.weights.row(v).minCoeff(), 0.0);
    ASSERT_LE((b.weights.row(v).array() > 0).count(), 4);
    if (b.v_template(v, 0) <= 0.06) continue;
    for (int j : right) ASSERT_EQ(b.weights(v, j), 0.0) << "vertex " << v << " (left side) on " << body_layout(BodyFamily::Smpl).names[size_t(j)];
  }
}

TEST(NeutralBody, RegressorReproducesTheRestJoints) {
  const BodyModel& b = test::neutral_body();
  BodyShape s = shape_body(b, {});
  auto want = neutral_rest_joints(1.70);
  for (int j = 0; j < kSmplJoints; ++j) EXPECT_LT((s.joints[size_t(j)] - want[size_t(j)]).norm(), 1e-9) << body_layout(BodyFamily::Smpl).names[size_t(j)];
}

TEST(NeutralBody, ShapesDoWhatTheirNamesSay) {
  const BodyModel& b = test::neutral_body();
  auto with = [&](int k, double v) {
    std::vector<double> beta(8, 0.0);
    beta[size_t(k)] = v;
    return shape_body(b, beta);
  };
  BodyShape rest = shape_body(b, {});
  EXPECT_NEAR(stature(with(0, 1).vertices) / stature(rest.vertices), 1.03, 1e-9) << "height: +3 % per unit";
  TriangleMesh r{rest.vertices, b.faces}, heavy{with(1, 2).vertices, b.faces};
  EXPECT_GT(signed_volume(heavy), 1.2 * signed_volume(r)) << "weight";
  auto span = [](const BodyShape& s) { return s.joints[kLShoulderS].x() - s.joints[kRShoulderS].x(); };
  EXPECT_GT(span(with(2, 1)), span(rest) + 0.015) << "shoulder width";
  auto hips = [](const BodyShape& s) { return s.joints[kLHipS].x() - s.joints[kRHipS].x(); };
  EXPECT_GT(hips(with(3, 1)), hips(rest) + 0.01) << "hip width";
  EXPECT_NEAR(with(4, 1).joints[kLHipS].y() - rest.joints[kLHipS].y(), 0.012 * 1.70, 2e-3) << "leg length";
  EXPECT_NEAR(with(4, 1).joints[kLAnkleS].y(), rest.joints[kLAnkleS].y(), 2e-3) << "the ankles stay near the floor";
  auto reach = [](const BodyShape& s) { return s.joints[kLWristS].x() - s.joints[kLShoulderS].x(); };
  EXPECT_GT(reach(with(5, 1)), reach(rest) + 0.01) << "arm length";
  auto torso = [](const BodyShape& s) { return s.joints[kNeckS].y() - s.joints[kPelvis].y(); };
  EXPECT_GT(torso(with(6, 1)), torso(rest) + 0.01) << "torso length";
  EXPECT_GT(with(7, 1).vertices.col(2).maxCoeff(), rest.vertices.col(2).maxCoeff() - 1e-9) << "belly";
  double front_before = 0, front_after = 0;
  BodyShape belly = with(7, 1);
  for (int v = 0; v < b.vertices(); ++v)
    if (std::abs(rest.vertices(v, 1) - 1.07) < 0.05 && std::abs(rest.vertices(v, 0)) < 0.05) {
      front_before = std::max(front_before, rest.vertices(v, 2));
      front_after = std::max(front_after, belly.vertices(v, 2));
    }
  EXPECT_GT(front_after, front_before + 0.02) << "belly: the abdomen comes forward";
}

TEST(NeutralBody, GenerateRebuildsTheShippedFile) {
  test::ScratchDir dir;
  std::string out;
  ASSERT_EQ(test::run_strider("body generate -q -o " + (dir / "a.npz").string(), &out), 0) << out;
  ASSERT_EQ(test::run_strider("body generate -q -o " + (dir / "b.npz").string(), &out), 0) << out;
  EXPECT_EQ(read_file(dir / "a.npz"), read_file(dir / "b.npz")) << "bit for bit from run to run";
  // Against the committed body: equal in every value (bytes too on the
  // machine that generated it; other CPUs may round the last bit apart).
  BodyModel shipped = read_body_npz(std::filesystem::path(STRIDER_TEST_DIR) / ".." / "smpl" / "strider_neutral.npz");
  BodyModel fresh = read_body_npz(dir / "a.npz");
  ASSERT_EQ(fresh.vertices(), shipped.vertices());
  ASSERT_EQ(fresh.faces, shipped.faces);
  EXPECT_LT((fresh.v_template - shipped.v_template).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((fresh.weights - shipped.weights).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((fresh.shapedirs - shipped.shapedirs).cwiseAbs().maxCoeff(), 1e-9);
}

// Without -o the body goes beside the shipped one, never over the tracked
// file (issue 17), and the command says whether the bytes match it.
TEST(NeutralBody, GenerateWithoutOutWritesBesideTheShippedFile) {
  test::ScratchDir dir;
  const std::filesystem::path shipped = std::filesystem::path(STRIDER_TEST_DIR) / ".." / "smpl" / "strider_neutral.npz";
  const auto before = std::filesystem::last_write_time(shipped);
  std::string out;
  ASSERT_EQ(test::run_shell("cd " + dir.path().string() + " && " + test::strider_binary() + " body generate", &out), 0) << out;
  EXPECT_TRUE(std::filesystem::exists(dir / "renders" / "strider_neutral.npz")) << out;
  EXPECT_EQ(std::filesystem::last_write_time(shipped), before) << "the tracked body was not touched";
  EXPECT_TRUE(out.find("the same bytes as") != std::string::npos || out.find("differs from") != std::string::npos) << out;
}
