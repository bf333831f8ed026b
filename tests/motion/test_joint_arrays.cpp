// Joint-position arrays as research code writes them (motion/joint_arrays.h):
// each shape, layout, up axis and unit, written here and read back.
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "core/npz.h"
#include "motion/joint_arrays.h"
#include "motion/load.h"
#include "motion/synthetic.h"
#include "test_support.h"

namespace strider {
namespace {

// The SMPL joint each of HumanML3D's 22 stands at, in terms of strider's 21:
// a joint of the walk, or the midpoint of two.
struct SmplFrom {
  int a, b;
};
const SmplFrom kSmpl22[22] = {{kHips, kHips},           {kLHip, kLHip},           {kRHip, kRHip},       {kLowerBack, kLowerBack},
                              {kLKnee, kLKnee},         {kRKnee, kRKnee},         {kLowerBack, kSpine}, {kLAnkle, kLAnkle},
                              {kRAnkle, kRAnkle},       {kSpine, kSpine},         {kLToe, kLToe},       {kRToe, kRToe},
                              {kNeck, kNeck},           {kNeck, kLShoulder},      {kNeck, kRShoulder},  {kHead, kHead},
                              {kLShoulder, kLShoulder}, {kRShoulder, kRShoulder}, {kLElbow, kLElbow},   {kRElbow, kRElbow},
                              {kLWrist, kLWrist},       {kRWrist, kRWrist}};

enum class Order { TJ3, J3T, NJ3T };

// The walk as a float32 smpl22 array: `unit` file units per metre, Z up when asked.
std::filesystem::path write_smpl22(const test::ScratchDir& dir, const JointMotion& walk, Order order, double per_metre, bool z_up,
                                   int batch = 1) {
  const size_t T = size_t(walk.frames()), J = 22;
  std::vector<float> v(size_t(batch) * T * J * 3);
  for (int n = 0; n < batch; ++n)
    for (size_t t = 0; t < T; ++t)
      for (size_t j = 0; j < J; ++j) {
        Vec3 p = 0.5 * (walk.at(int(t), kSmpl22[j].a) + walk.at(int(t), kSmpl22[j].b)) * per_metre;
        p.x += n;  // each sample of a batch a metre further along x
        if (z_up) p = Vec3(p.x, -p.z, p.y);
        for (size_t k = 0; k < 3; ++k) {
          size_t i = order == Order::TJ3 ? (t * J + j) * 3 + k : order == Order::J3T ? (j * 3 + k) * T + t : ((n * J + j) * 3 + k) * T + t;
          v[i] = float(k == 0 ? p.x : k == 1 ? p.y : p.z);
        }
      }
  std::vector<size_t> shape = order == Order::TJ3   ? std::vector<size_t>{T, J, 3}
                              : order == Order::J3T ? std::vector<size_t>{J, 3, T}
                                                    : std::vector<size_t>{size_t(batch), J, 3, T};
  std::ofstream(dir / "motion.npy", std::ios::binary) << encode_npy(npy_float32(v, shape));
  return dir / "motion.npy";
}

void expect_same_walk(const JointMotion& read, const JointMotion& walk, double x_shift = 0) {
  ASSERT_EQ(read.frames(), walk.frames());
  for (int t = 0; t < walk.frames(); t += 7)
    for (int j : {int(kHips), int(kLAnkle), int(kRToe), int(kSpine), int(kHead), int(kLWrist)}) {
      Vec3 e = walk.at(t, j) + Vec3(x_shift, 0, 0);
      EXPECT_NEAR(glm::length(read.at(t, j) - e), 0, 1e-4) << "frame " << t << " joint " << kJointNames[size_t(j)];
    }
}

TEST(JointArrays, ReadsHumanML3DOrderInEachShapeUnitAndUpAxis) {
  test::ScratchDir dir;
  JointMotion walk = test::walking_motion(40);
  JointMotion a = read_joint_array(write_smpl22(dir, walk, Order::TJ3, 1.0, false));
  EXPECT_EQ(a.fps, 20);  // HumanML3D's rate, the layout's default
  expect_same_walk(a, walk);
  expect_same_walk(read_joint_array(write_smpl22(dir, walk, Order::J3T, 100.0, false)), walk);  // centimetres
  expect_same_walk(read_joint_array(write_smpl22(dir, walk, Order::TJ3, 1000.0, true)), walk);  // millimetres, Z up
  JointArrayOptions second;
  second.sample = 2;
  expect_same_walk(read_joint_array(write_smpl22(dir, walk, Order::NJ3T, 1.0, true, 3), second), walk, 2.0);
  // The hand tip lies past the wrist, along the forearm.
  Vec3 forearm = walk.at(5, kLWrist) - walk.at(5, kLElbow);
  EXPECT_NEAR(glm::length(a.at(5, kLHandTip) - (walk.at(5, kLWrist) + 0.4 * forearm)), 0, 1e-4);
}

TEST(JointArrays, LoadsAt60FpsOnTheGround) {
  test::ScratchDir dir;
  JointMotion walk = test::walking_motion(40);
  JointMotion m = load_motion(write_smpl22(dir, walk, Order::TJ3, 1.0, false));
  EXPECT_EQ(m.fps, 60);
  EXPECT_EQ(m.frames(), 1 + 39 * 3);  // 39 intervals of 1/20 s
  // Frame 3 at 60 fps is frame 1 of the array.
  EXPECT_NEAR(glm::length((m.at(3, kHead) - m.at(0, kHead)) - (walk.at(1, kHead) - walk.at(0, kHead))), 0, 1e-4);
  double lowest = 1e9;
  for (int f = 0; f < m.frames(); ++f)
    for (int j : kFootJoints) lowest = std::min(lowest, m.at(f, j).y);
  EXPECT_NEAR(lowest, 0, 1e-6);
}

TEST(JointArrays, BadArraysAreLocatedErrors) {
  test::ScratchDir dir;
  JointMotion walk = test::walking_motion(40);
  auto path = write_smpl22(dir, walk, Order::TJ3, 1.0, false);
  auto message = [&](const JointArrayOptions& o, const std::filesystem::path& p) {
    return test::input_error_of([&] { read_joint_array(p, o); });
  };
  JointArrayOptions o;
  o.layout = "smpl24";
  EXPECT_NE(message(o, path).find("has 22 joints; layout smpl24 has 24"), std::string::npos) << message(o, path);
  o.layout = "h36m99";
  EXPECT_NE(message(o, path).find("unknown joint layout 'h36m99'"), std::string::npos);
  o = {};
  o.sample = 1;
  std::ofstream(dir / "batch.npy", std::ios::binary) << encode_npy(npy_float32(std::vector<float>(2 * 22 * 3 * 5, 0.f), {2, 22, 3, 5}));
  o.sample = 2;
  EXPECT_NE(message(o, dir / "batch.npy").find("sample 2 of a batch of 2"), std::string::npos) << message(o, dir / "batch.npy");
  std::ofstream(dir / "odd.npy", std::ios::binary) << encode_npy(npy_float32(std::vector<float>(40 * 19 * 3, 0.f), {40, 19, 3}));
  EXPECT_NE(message({}, dir / "odd.npy").find("19 joints per frame fit no joint layout"), std::string::npos)
      << message({}, dir / "odd.npy");
  std::vector<float> nan(40 * 22 * 3, 1.f);
  nan[100] = std::nanf("");
  std::ofstream(dir / "nan.npy", std::ios::binary) << encode_npy(npy_float32(nan, {40, 22, 3}));
  EXPECT_NE(message({}, dir / "nan.npy").find("not a finite number"), std::string::npos);
  std::ofstream(dir / "flat.npy", std::ios::binary) << encode_npy(npy_float32(std::vector<float>(40 * 22 * 3, 0.f), {40, 22, 3}));
  EXPECT_NE(message({}, dir / "flat.npy").find("head is below the feet"), std::string::npos) << message({}, dir / "flat.npy");
  EXPECT_NE(message({}, dir / "flat.npy").find("flat.npy"), std::string::npos);
}

TEST(JointArrays, WrittenArraysReadBackInEveryLayout) {
  test::ScratchDir dir;
  JointMotion walk = test::walking_motion(90);
  for (const JointLayout& layout : joint_layouts()) {
    write_joint_array(dir / "w.npy", walk, layout, 60);
    JointArrayOptions o;
    o.array_fps = 60;
    JointMotion back = read_joint_array(dir / "w.npy", o);
    ASSERT_EQ(back.frames(), walk.frames()) << layout.name;
    for (int t = 0; t < walk.frames(); t += 11)
      for (int j = 0; j < kJoints; ++j) {
        // smpl22 and h36m17 have no hands: their tips are estimated from
        // the forearm; h36m17 has no toes; H3.6M's lower back is halfway up
        // its spine (test_joint_layouts.cpp bounds these on capture).
        const bool tip = j == kLHandTip || j == kRHandTip, toe = j == kLToe || j == kRToe;
        if ((layout.name == "smpl22" || layout.name == "h36m17") && tip) continue;
        if (layout.name == "h36m17" && toe) continue;
        if (layout.name.rfind("h36m", 0) == 0 && j == kLowerBack) continue;
        EXPECT_NEAR(glm::length(back.at(t, j) - walk.at(t, j)), 0, 1e-5) << layout.name << " frame " << t << " " << kJointNames[size_t(j)];
      }
  }
  // At the layout's own rate: HumanML3D's 20 fps, a third of the frames.
  write_joint_array(dir / "h.npy", walk, *find_joint_layout("smpl22"));
  JointMotion h = read_joint_array(dir / "h.npy");
  EXPECT_EQ(h.frames(), 30);
  EXPECT_NEAR(glm::length(h.at(10, kHead) - walk.at(30, kHead)), 0, 1e-5);
}

// MDM's results.npy (scenes/examples/mdm_results.npy, numpy's pickle of its
// results dict): each sample by --sample, cut to its `lengths`, named by its prompt.
TEST(JointArrays, ReadsMdmResultsWithTheirPromptsAndLengths) {
  const std::filesystem::path mdm = std::filesystem::path(STRIDER_SOURCE_DIR) / "scenes" / "examples" / "mdm_results.npy";
  JointArrayOptions o;
  const JointMotion first = read_joint_array(mdm, o);
  o.sample = 1;
  const JointMotion second = read_joint_array(mdm, o);
  EXPECT_EQ(first.frames(), 79);
  EXPECT_EQ(second.frames(), 39);  // its length, not the padded 79
  EXPECT_EQ(first.fps, 20);        // smpl22's rate
  EXPECT_EQ(second.name, "the same walk, two seconds shorter");
  for (int t = 0; t < 39; t += 7) EXPECT_EQ(first.at(t, kHead), second.at(t, kHead)) << t;
  o.sample = 2;
  try {
    read_joint_array(mdm, o);
    ADD_FAILURE() << "sample 2 of 2 was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sample 2 of a batch of 2 (expected 0 to 1)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace strider
