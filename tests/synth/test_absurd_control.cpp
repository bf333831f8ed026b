// No blow-ups (issue 12): whatever the control asks (40 m/s, 3,000 deg/s, a
// jump in position, NaN, infinity), every synthesizer returns a finite,
// human-sized body: no bone far from its length on a plain walk, every joint
// within reach of the root, and the root the request wherever it is finite.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/log.h"
#include "synth/model_registry.h"
#include "synth/synthesizer.h"
#include "test_support.h"

using namespace strider;

namespace {

constexpr double kPi = 3.14159265358979323846;

// (N, 3) in feature units: sideways, forward m/frame; yaw rad/frame at 60 fps.
MatrixF steady(int n, double side_m_s, double fwd_m_s, double turn_deg_s) {
  MatrixF c(n, 3);
  for (int t = 0; t < n; ++t) {
    c(t, 0) = float(side_m_s / 60);
    c(t, 1) = float(fwd_m_s / 60);
    c(t, 2) = float(turn_deg_s * kPi / 180 / 60);
  }
  return c;
}

std::array<double, kJoints> median_bones(const Features& f) {
  std::array<double, kJoints> out{};
  for (int j = 1; j < kJoints; ++j) {
    std::vector<double> v;
    for (int t = 0; t < f.frames(); ++t) {
      const double* r = f.row(t);
      int p = kParents[size_t(j)];
      v.push_back(std::hypot(r[3 + 3 * j] - r[3 + 3 * p], r[4 + 3 * j] - r[4 + 3 * p], r[5 + 3 * j] - r[5 + 3 * p]));
    }
    std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
    out[size_t(j)] = v[v.size() / 2];
  }
  return out;
}

void expect_human(const Features& f, const std::array<double, kJoints>& walk_bones, const std::string& what) {
  double worst_ratio = 1, farthest = 0;
  int worst_joint = 0, worst_frame = 0, far_joint = 0, far_frame = 0;
  bool finite = true;
  for (int t = 0; t < f.frames(); ++t) {
    const double* r = f.row(t);
    for (int k = 0; k < kFeatures; ++k) finite = finite && std::isfinite(r[k]);
    for (int j = 0; j < kJoints; ++j) {
      const double reach = std::hypot(r[3 + 3 * j], r[4 + 3 * j], r[5 + 3 * j]);
      if (reach > farthest) farthest = reach, far_joint = j, far_frame = t;
      // Hand tips are end sites whose length differs most between rigs (the
      // motion-matching database mixes them); every other bone counts.
      if (j == 0 || j == kLHandTip || j == kRHandTip) continue;
      int p = kParents[size_t(j)];
      double len = std::hypot(r[3 + 3 * j] - r[3 + 3 * p], r[4 + 3 * j] - r[4 + 3 * p], r[5 + 3 * j] - r[5 + 3 * p]);
      double ratio = len / walk_bones[size_t(j)];
      if (std::abs(std::log(ratio)) > std::abs(std::log(worst_ratio))) worst_ratio = ratio, worst_joint = j, worst_frame = t;
    }
  }
  EXPECT_TRUE(finite) << what;
  // No blow-up: bones within ×0.15 .. ×3 of the plain walk's, joints within
  // 2.4 m of the root: an adult's overhead reach (about 1.3 × height). The
  // ConvAE pipeline at 40 m/s raises a hand 2.18 m high, 2.25 m from the root. (The raw ConvAE pipeline stretched its lower back ×5.5
  // at 40 m/s backward; short bones, toes and wrists, do bend out of shape
  // under such requests: worst measured ×0.19 and ×2.6, docs/synthesis.md.)
  const std::string where = what + ": bone to " + kJointNames[size_t(worst_joint)] + " at frame " + std::to_string(worst_frame);
  EXPECT_GT(worst_ratio, 0.15) << where << " (×" << worst_ratio << ")";
  EXPECT_LT(worst_ratio, 3.0) << where << " (×" << worst_ratio << ")";
  EXPECT_LT(farthest, 2.4) << what << ": " << kJointNames[size_t(far_joint)] << " at frame " << far_frame << ", "
                           << f.row(far_frame)[4 + 3 * far_joint] << " m up";
}

}  // namespace

TEST(AbsurdControl, EverySynthesizerKeepsAHumanBody) {
  std::error_code ec;
  if (!std::filesystem::exists(test::repository_root() / "models" / "footsteps.safetensors", ec)) GTEST_SKIP() << "no shipped weights";
  std::vector<std::string> kinds;  // every registered kind with shipped weights
  for (const ModelKind& k : model_kinds())
    if (std::filesystem::exists(mapper_path(test::repository_root() / "models", k.name), ec)) kinds.push_back(k.name);
  EXPECT_GE(kinds.size(), 3u) << "tae, convae and ffae are shipped";
  auto cmu = test::cmu_dir();
  test::ScratchDir dir;
  if (!cmu.empty()) {
    kinds.push_back("nn");
    // The sanitized build's motion matching searches a small database.
    if (test::kSanitized) cmu = test::cmu_subjects_dir(dir, test::kSanitizedEvalSubjects);
  } else
    std::fprintf(stderr, "AbsurdControl: ../shared/mocap/cmu not found, motion matching not swept\n");
  const int n = 300;
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  std::vector<std::pair<std::string, MatrixF>> controls;
  controls.push_back({"40 m/s forward", steady(n, 0, 40, 0)});
  controls.push_back({"40 m/s backward and sideways", steady(n, -40, -40, 0)});
  controls.push_back({"3,000 deg/s", steady(n, 0, 1.2, 3000)});
  MatrixF jump = steady(n, 0, 1.2, 0);
  jump(150, 1) = 100.f;  // 100 m in one frame
  jump(151, 0) = -60.f;
  controls.push_back({"a jump in position", jump});
  MatrixF holes = steady(n, 0.3, 1.2, 20);
  for (int t = 100; t < 140; ++t) holes(t, t % 3) = t % 2 ? nan : inf;
  controls.push_back({"NaN and infinity", holes});
  controls.push_back({"every channel NaN", MatrixF::Constant(n, 3, nan)});
  set_quiet(true);
  for (const std::string& kind : kinds) {
    SynthesizerPaths paths;
    paths.models = test::repository_root() / "models";
    if (!cmu.empty()) paths.data = cmu;
    paths.data_options.skeleton_for_subject["35"] = "09.asf";
    Synthesizer s(kind, paths);
    // The sanitized build refines in 10 steps of 40: the same code on each.
    SynthesisOptions options;
    if (test::kSanitized) options.constrain.iterations = 10;
    Features walk = s.synthesize(steady(n, 0, 1.3, 0), options).features;
    std::array<double, kJoints> bones = median_bones(walk);
    expect_human(walk, bones, kind + ", a plain walk");
    for (auto& [what, control] : controls) {
      Synthesis out = s.synthesize(control, options);
      ASSERT_EQ(out.features.frames(), n);
      expect_human(out.features, bones, kind + ", " + what);
      // The root is the request where it is finite and still where it is not.
      for (int t = 0; t < n; ++t)
        for (int k = 0; k < 3; ++k) {
          double want = std::isfinite(control(t, k)) ? control(t, k) : 0.0;
          ASSERT_FLOAT_EQ(float(out.features.row(t)[kFeatVelX + k]), float(want)) << kind << ", " << what;
        }
    }
  }
  set_quiet(false);
}
