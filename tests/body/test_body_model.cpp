// The body model: the .npz loader reads the official SMPL layout the test
// writes itself (compressed or not, float32, uint32 faces, SMPL's 4294967295
// root), rejects broken files by key, and strider's own writer round-trips.
#include <gtest/gtest.h>

#include "body/body_model.h"
#include "core/error.h"
#include "core/npz.h"
#include "test_support.h"

using namespace strider;

namespace {

// A tiny body in the official layout: a tetrahedron per... one tetrahedron, all joints at it.
NpzArchive official_layout(bool float32, bool smpl_root) {
  const size_t V = 4, B = 2;
  std::vector<double> v = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::vector<double> w(V * 24, 0.0), jr(24 * V, 0.25), sd(V * 3 * B, 0.0);
  for (size_t i = 0; i < V; ++i) w[i * 24 + i] = 1.0;
  for (size_t i = 0; i < V; ++i) sd[(i * 3 + 1) * B + 0] = 0.1;  // β0 raises every vertex
  NpzArchive z;
  auto f32 = [](const std::vector<double>& x) { return std::vector<float>(x.begin(), x.end()); };
  z["v_template"] = float32 ? npy_float32(f32(v), {V, 3}) : npy_float64(v, {V, 3});
  z["weights"] = float32 ? npy_float32(f32(w), {V, 24}) : npy_float64(w, {V, 24});
  z["J_regressor"] = npy_float64(jr, {24, V});
  z["shapedirs"] = npy_float64(sd, {V, 3, B});
  z["posedirs"] = npy_float64(std::vector<double>(V * 3 * 207, 0.0), {V, 3, 207});
  std::vector<int32_t> faces = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  z["f"] = npy_int32(faces, {4, 3});
  std::vector<double> kt(48);
  for (int j = 0; j < 24; ++j) {
    kt[size_t(j)] = body_layout(BodyFamily::Smpl).parents[size_t(j)] < 0 ? (smpl_root ? 4294967295.0 : -1.0) : body_layout(BodyFamily::Smpl).parents[size_t(j)];
    kt[size_t(24 + j)] = j;
  }
  z["kintree_table"] = npy_float64(kt, {2, 24});
  return z;
}

}  // namespace

TEST(BodyModel, ReadsTheOfficialLayoutCompressedOrNot) {
  test::ScratchDir dir;
  for (bool compress : {false, true})
    for (bool f32 : {false, true}) {
      auto path = dir / ("smpl_" + std::to_string(compress) + std::to_string(f32) + ".npz");
      write_npz(path, official_layout(f32, true), compress);
      BodyModel b = read_body_npz(path);
      EXPECT_EQ(b.vertices(), 4);
      EXPECT_EQ(b.faces.rows(), 4);
      EXPECT_EQ(b.shapes(), 2);
      EXPECT_EQ(b.posedirs.rows(), 12);
      EXPECT_EQ(b.parents, body_layout(BodyFamily::Smpl).parents) << "4294967295 is SMPL's root";
      EXPECT_DOUBLE_EQ(b.shapedirs(3 * 2 + 1, 0), 0.1) << "(V, 3, B) maps to row 3v + axis";
      EXPECT_DOUBLE_EQ(b.v_template(1, 0), 1.0);
    }
}

TEST(BodyModel, WriterRoundTrips) {
  test::ScratchDir dir;
  write_npz(dir / "a.npz", official_layout(false, false));
  BodyModel a = read_body_npz(dir / "a.npz");
  a.shape_names = {"up", "none"};
  write_body_npz(dir / "b.npz", a);
  BodyModel b = read_body_npz(dir / "b.npz");
  EXPECT_EQ(b.v_template, a.v_template);
  EXPECT_EQ(b.faces, a.faces);
  EXPECT_EQ(b.weights, a.weights);
  EXPECT_EQ(b.j_regressor, a.j_regressor);
  EXPECT_EQ(b.shapedirs, a.shapedirs);
  EXPECT_EQ(b.posedirs, a.posedirs);
  EXPECT_EQ(b.shape_names, a.shape_names);
}

TEST(BodyModel, BrokenFilesNameTheKey) {
  test::ScratchDir dir;
  auto expect_error = [&](NpzArchive z, const std::string& needle) {
    write_npz(dir / "bad.npz", z);
    try {
      read_body_npz(dir / "bad.npz");
      ADD_FAILURE() << "expected an error containing " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.npz"), std::string::npos) << e.what();
    }
  };
  NpzArchive z = official_layout(false, true);
  z.erase("J_regressor");
  expect_error(z, "J_regressor: missing");
  z = official_layout(false, true);
  z["f"] = npy_int32({0, 1, 9}, {1, 3});
  expect_error(z, "f: face 0 names vertex 9");
  z = official_layout(false, true);
  z["weights"] = npy_float64(std::vector<double>(4 * 24, 0.5), {4, 24});
  expect_error(z, "weights: the weights of vertex 0 sum to");
  z = official_layout(false, true);
  z["shapedirs"] = npy_float64(std::vector<double>(4 * 2, 0.0), {4, 2});
  expect_error(z, "shapedirs: expected shape (V, 3, B)");
}
