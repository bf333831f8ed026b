// glTF export: the .glb reads back with tinygltf, holds one skinned mesh,
// 24 joints and one animation, and skinning it the way glTF viewers do
// (global node transforms × inverse bind matrices, 4 weights) gives the
// same vertices as strider's own skinning. With Node and the Khronos
// validator installed (tools/strider test puts it in build/node_modules), the file also validates.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <cstdlib>

#include "body/fit.h"
#include "body/neutral_body.h"
#include "compose/gltf_export.h"
#include "motion/synthetic.h"
#include "test_support.h"

using namespace strider;

namespace {

template <typename T>
const T* data_of(const tinygltf::Model& m, int accessor) {
  const tinygltf::Accessor& a = m.accessors[size_t(accessor)];
  const tinygltf::BufferView& v = m.bufferViews[size_t(a.bufferView)];
  return reinterpret_cast<const T*>(m.buffers[size_t(v.buffer)].data.data() + v.byteOffset + a.byteOffset);
}

}  // namespace

TEST(GltfExport, RoundTripsAndSkinsLikeStrider) {
  static const BodyModel body = generate_neutral_body();
  JointMotion motion = test::walking_motion(40, 1.2, 0.3);
  BodyFit fit = fit_body(body, motion);
  test::ScratchDir dir;
  GltfExportInfo info = write_body_glb(dir / "walk.glb", body, fit, 60, "walk");
  EXPECT_EQ(info.frames, 40);

  tinygltf::Model m;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&m, &err, &warn, (dir / "walk.glb").string())) << err;
  ASSERT_EQ(m.meshes.size(), 1u);
  ASSERT_EQ(m.skins.size(), 1u);
  ASSERT_EQ(m.skins[0].joints.size(), 24u);
  ASSERT_EQ(m.animations.size(), 1u);
  EXPECT_EQ(m.animations[0].channels.size(), 25u) << "24 rotations and the root's translation";
  const tinygltf::Primitive& prim = m.meshes[0].primitives[0];
  const int V = int(m.accessors[size_t(prim.attributes.at("POSITION"))].count);
  ASSERT_EQ(V, body.vertices());

  // Skin frame 17 as a glTF viewer would.
  const int frame = 17;
  std::vector<Eigen::Matrix4d> global(24);
  for (int j = 0; j < 24; ++j) {
    const tinygltf::Node& n = m.nodes[size_t(j)];
    Eigen::Vector3d t(n.translation[0], n.translation[1], n.translation[2]);
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    for (auto& ch : m.animations[0].channels) {
      if (ch.target_node != j) continue;
      const int out = m.animations[0].samplers[size_t(ch.sampler)].output;
      if (ch.target_path == "rotation") {
        const float* r = data_of<float>(m, out) + 4 * frame;
        q = Eigen::Quaterniond(r[3], r[0], r[1], r[2]);
      } else {
        const float* p = data_of<float>(m, out) + 3 * frame;
        t = Eigen::Vector3d(p[0], p[1], p[2]);
      }
    }
    Eigen::Matrix4d local = Eigen::Matrix4d::Identity();
    local.topLeftCorner<3, 3>() = q.normalized().toRotationMatrix();
    local.topRightCorner<3, 1>() = t;
    global[size_t(j)] = body.parents[size_t(j)] < 0 ? local : Eigen::Matrix4d(global[size_t(body.parents[size_t(j)])] * local);
  }
  const float* pos = data_of<float>(m, prim.attributes.at("POSITION"));
  const uint16_t* jts = data_of<uint16_t>(m, prim.attributes.at("JOINTS_0"));
  const float* wts = data_of<float>(m, prim.attributes.at("WEIGHTS_0"));
  const float* ibm = data_of<float>(m, m.skins[0].inverseBindMatrices);
  PosedBody ours;
  pose_body(body, shape_body(body, fit.betas), fit.poses[frame], ours);
  double worst = 0;
  for (int v = 0; v < V; ++v) {
    Eigen::Vector4d p(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2], 1), sum = Eigen::Vector4d::Zero();
    for (int k = 0; k < 4; ++k) {
      const int j = jts[4 * v + k];
      Eigen::Matrix4d inv = Eigen::Map<const Eigen::Matrix4f>(ibm + 16 * j).cast<double>();  // column-major
      sum += double(wts[4 * v + k]) * (global[size_t(j)] * inv * p);
    }
    worst = std::max(worst, (sum.head<3>() - ours.vertices.row(v).transpose()).norm());
  }
  EXPECT_LT(worst, 1e-4) << "metres: float storage only";
}

TEST(GltfExport, ValidatesWithTheKhronosValidatorWhenInstalled) {
  const std::string script = std::string(STRIDER_TEST_DIR) + "/../tools/gltf_validate.js";
  // Where tools/strider test installs it (build/node_modules), and NODE_PATH's folders.
  const std::string modules = (std::filesystem::path(test::strider_binary()).parent_path() / "node_modules").string();
  const std::string node = "NODE_PATH=\"" + modules + "${NODE_PATH:+:$NODE_PATH}\" node";
  if (std::system((node + " -e \"require('gltf-validator')\" > /dev/null 2>&1").c_str()) != 0)
    GTEST_SKIP() << "Node with the gltf-validator package is not installed (tools/strider test installs it when npm is here)";
  static const BodyModel body = generate_neutral_body();
  JointMotion motion = test::walking_motion(20);
  test::ScratchDir dir;
  write_body_glb(dir / "w.glb", body, fit_body(body, motion), 60, "w");
  std::string cmd = node + " " + script + " " + (dir / "w.glb").string();
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

TEST(GltfExport, OpensInBlenderWhenInstalled) {
  if (std::system("command -v blender > /dev/null 2>&1") != 0) GTEST_SKIP() << "Blender is not installed";
  static const BodyModel body = generate_neutral_body();
  JointMotion motion = test::walking_motion(120, 1.2, 0.2);
  test::ScratchDir dir;
  write_body_glb(dir / "w.glb", body, fit_body(body, motion), 60, "w");
  const std::string cmd = "blender -b --factory-startup --python-exit-code 3 --python " + std::string(STRIDER_TEST_DIR) +
                          "/../tools/blender_check.py -- " + (dir / "w.glb").string() + " --frames 120 > blender.log 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd << " (see blender.log in the build folder)";
}
