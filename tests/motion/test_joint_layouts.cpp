// Joint layouts (motion/joint_layouts.h): Human3.6M's two skeletons on real
// capture, and layouts given as TOML files.
#include <gtest/gtest.h>

#include <fstream>

#include "core/files.h"
#include "core/npz.h"
#include "motion/joint_arrays.h"
#include "motion/load.h"
#include "motion/synthetic.h"
#include "test_support.h"

namespace strider {
namespace {

struct Miss {
  double mean = 0, max = 0;
};

Miss miss(const JointMotion& a, const JointMotion& b, std::initializer_list<int> joints) {
  Miss m;
  int n = 0;
  for (int t = 0; t < a.frames(); ++t)
    for (int j : joints) {
      const double d = glm::length(a.at(t, j) - b.at(t, j));
      m.mean += d, m.max = std::max(m.max, d), ++n;
    }
  m.mean /= n;
  return m;
}

// CMU capture written in each H3.6M layout and read back: the joints both
// skeletons have come back exactly; the lower back (halfway up H3.6M's
// spine), h36m17's derived toes and its hand tips (from the forearm) come
// back within the bounds a rendered body and the foot contacts can live with.
TEST(JointLayouts, H36mArraysReadBackCmuCapture) {
  const auto cmu = test::cmu_dir();
  if (cmu.empty()) GTEST_SKIP() << "../shared/mocap/cmu not found";
  test::ScratchDir dir;
  for (const char* clip : {"asfamc/16_15.amc", "asfamc/08_01.amc", "asfamc/105_05.amc", "asfamc/39_01.amc"}) {
    const JointMotion truth = load_motion(cmu / clip);
    for (const char* name : {"h36m17", "h36m32"}) {
      write_joint_array(dir / "h.npy", truth, *find_joint_layout(name), 60);
      JointArrayOptions o;
      o.array_fps = 60;
      JointMotion back = read_joint_array(dir / "h.npy", o);
      place_on_ground(back);
      ASSERT_EQ(back.frames(), truth.frames());
      const bool h17 = std::string(name) == "h36m17";
      // The truth is on the ground; so is what came back (its lowest foot joint may differ with derived toes).
      const double lift = back.at(0, kHips).y - truth.at(0, kHips).y;
      for (Vec3& p : back.positions) p.y -= lift;
      EXPECT_LT(miss(back, truth, {kHips, kLKnee, kRAnkle, kSpine, kHead, kLWrist, kRElbow}).max, 1e-5) << clip << " " << name;
      const Miss lower_back = miss(back, truth, {kLowerBack});
      EXPECT_LT(lower_back.mean, 0.03) << clip << " " << name;
      if (h17) {
        const Miss toes = miss(back, truth, {kLToe, kRToe}), tips = miss(back, truth, {kLHandTip, kRHandTip});
        EXPECT_LT(toes.mean, 0.04) << clip;  // measured 25-32 mm
        EXPECT_LT(toes.max, 0.11) << clip;   // measured 73-91 mm
        EXPECT_LT(tips.mean, 0.07) << clip;  // as smpl22's, which has no hands either
        std::printf("%s %s: lower back %.1f mm mean; derived toes %.1f mm mean, %.1f max; hand tips %.1f mm mean\n", clip, name,
                    lower_back.mean * 1000, toes.mean * 1000, toes.max * 1000, tips.mean * 1000);
      } else {
        EXPECT_LT(miss(back, truth, {kLToe, kRToe, kLHandTip, kRHandTip}).max, 1e-5) << clip;
      }
    }
  }
}

// A layout the built-ins lack, as a TOML file: HumanML3D's joints written
// in reverse order under other names, placed by name, by index and by a
// blend, with the hand tips left out. It reads as the smpl22 array does.
TEST(JointLayouts, TomlLayoutReadsAnArrayInItsOwnOrder) {
  test::ScratchDir dir;
  const JointMotion walk = test::walking_motion(40);
  const JointLayout& smpl22 = *find_joint_layout("smpl22");
  write_joint_array(dir / "smpl22.npy", walk, smpl22);
  const std::string bytes = read_file(dir / "smpl22.npy");
  const NpyArray a = decode_npy(std::vector<uint8_t>(bytes.begin(), bytes.end()), "smpl22.npy");
  const std::vector<double> v = a.to_doubles("smpl22.npy");
  const size_t T = a.shape[0], J = 22;
  std::vector<float> reversed(v.size());
  for (size_t t = 0; t < T; ++t)
    for (size_t j = 0; j < J; ++j)
      for (size_t k = 0; k < 3; ++k) reversed[(t * J + (J - 1 - j)) * 3 + k] = float(v[(t * J + j) * 3 + k]);
  std::ofstream(dir / "mine.npy", std::ios::binary) << encode_npy(npy_float32(reversed, {T, J, 3}));
  std::string names, joints;
  for (size_t j = 0; j < J; ++j) names += std::string(j ? ", " : "") + "\"J_" + smpl22.names[J - 1 - j] + "\"";
  for (int j = 0; j < kJoints; ++j) {
    const JointBlend b = smpl22.source[size_t(j)];
    if (j == kLHandTip || j == kRHandTip) continue;  // derived, as smpl22's are
    const std::string name = kJointNames[size_t(j)];
    if (j == kHips)
      joints += name + " = " + std::to_string(J - 1 - size_t(b.a)) + "\n";  // by index
    else if (j == kSpine)
      joints += name + " = [\"J_" + smpl22.names[size_t(b.a)] + "\", \"j_neck\", 0]\n";  // a blend, any case
    else
      joints += name + " = \"J_" + smpl22.names[size_t(b.a)] + "\"\n";
  }
  const auto toml = dir.write("mine.toml", "name = \"my model\"\nfps = 20\nnames = [" + names + "]\n[joints]\n" + joints);
  JointArrayOptions mine;
  mine.layout = toml.string();
  const JointMotion got = read_joint_array(dir / "mine.npy", mine), want = read_joint_array(dir / "smpl22.npy");
  ASSERT_EQ(got.frames(), want.frames());
  EXPECT_EQ(got.fps, 20);
  for (int t = 0; t < got.frames(); ++t)
    for (int j = 0; j < kJoints; ++j) EXPECT_NEAR(glm::length(got.at(t, j) - want.at(t, j)), 0, 1e-9) << t << " " << kJointNames[size_t(j)];
  // Through the loader with its other options, as --layout FILE gives it.
  LoadOptions lo;
  lo.layout = toml.string();
  EXPECT_EQ(load_motion(dir / "mine.npy", lo).frames(), load_motion(dir / "smpl22.npy").frames());
}

TEST(JointLayouts, BadLayoutFilesNameTheirLineAndKey) {
  test::ScratchDir dir;
  auto error_of = [&](const std::string& text) {
    const auto path = dir.write("bad.toml", text);
    return test::input_error_of([&] { read_joint_layout(path); });
  };
  const std::string names = "names = [\"a\", \"b\", \"c\", \"d\"]\n";
  EXPECT_NE(error_of("fps = 20\n" + names + "[joints]\nhips = \"e\"\n").find("bad.toml:4: joints.hips: 'e' is not in names"),
            std::string::npos);
  EXPECT_NE(error_of("fps = 20\n" + names + "[joints]\nhips = 4\n").find("bad.toml:4: joints.hips: joint index 4 (expected 0 to 3)"),
            std::string::npos);
  EXPECT_NE(error_of("fps = 20\n" + names + "[joints]\nhips = [\"a\", \"b\"]\n").find("joints.hips: expected [a, b, at]"), std::string::npos);
  EXPECT_NE(error_of("fps = 20\n" + names + "[joints]\nhipz = \"a\"\n").find("bad.toml:4: joints.hipz: not one of the 21 joints"),
            std::string::npos);
  EXPECT_NE(error_of("fps = 20\n" + names + "[joints]\nhips = \"a\"\n").find("joints: does not place: l_hip, l_knee"), std::string::npos);
  EXPECT_NE(error_of(names + "[joints]\n").find("bad.toml: fps: missing"), std::string::npos);
  EXPECT_NE(error_of("fps = -1\n" + names).find("bad.toml:1: fps: expected a frame rate"), std::string::npos);
  EXPECT_NE(error_of("fps = 20\nnames = [\"a\", \"A\", \"c\", \"d\"]\n").find("bad.toml:2: names: 'A' is named twice"), std::string::npos);
  EXPECT_NE(error_of("fps = 20\n" + names + "colour = 1\n").find("bad.toml:3: colour: unknown key"), std::string::npos);
  EXPECT_NE(error_of("fps = 20\nnames = [\n").find("bad.toml:"), std::string::npos);
  // An array of another joint count than the layout's names.
  const auto path = dir.write("four.toml", "fps = 20\n" + names + "[joints]\n" + [] {
    std::string j;
    for (const char* n : kJointNames) j += std::string(n) + " = 0\n";
    return j;
  }());
  write_joint_array(dir / "w.npy", test::walking_motion(10), *find_joint_layout("smpl22"));
  JointArrayOptions o;
  o.layout = path.string();
  EXPECT_NE(test::input_error_of([&] { read_joint_array(dir / "w.npy", o); }).find("has 22 joints; layout four has 4"), std::string::npos);
}

}  // namespace
}  // namespace strider
