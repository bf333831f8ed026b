#include "body/body_model.h"

#include <cmath>

#include "core/error.h"
#include "core/npz.h"

namespace strider {

namespace {

const NpyArray& need(const NpzArchive& z, const std::string& key, const std::string& ctx) {
  auto it = z.find(key);
  if (it == z.end()) fail(Where{ctx, 0, key}, "missing (an SMPL-layout body .npz needs v_template, f, weights, J_regressor, shapedirs, kintree_table)");
  return it->second;
}

std::vector<double> values(const NpyArray& a, const std::string& key, const std::string& ctx,
                           const std::vector<size_t>& shape) {
  if (a.shape != shape) {
    std::string want, got;
    for (size_t s : shape) want += (want.empty() ? "" : ", ") + std::to_string(s);
    for (size_t s : a.shape) got += (got.empty() ? "" : ", ") + std::to_string(s);
    fail(Where{ctx, 0, key}, "expected shape (" + want + "), found (" + got + ")");
  }
  std::vector<double> v = a.to_doubles(ctx + ": " + key);
  for (double x : v)
    if (!std::isfinite(x)) fail(Where{ctx, 0, key}, "holds a value that is not finite");
  return v;
}

MatrixXdR matrix(const std::vector<double>& v, Eigen::Index rows, Eigen::Index cols) {
  return Eigen::Map<const MatrixXdR>(v.data(), rows, cols);
}

}  // namespace

std::filesystem::path default_body_path() {
  std::filesystem::path here = "smpl/strider_neutral.npz";
  std::error_code ec;
  if (std::filesystem::exists(here, ec)) return here;
  return std::filesystem::path(STRIDER_SOURCE_DIR) / "smpl" / "strider_neutral.npz";
}

BodyModel read_body_npz(const std::filesystem::path& path) {
  const std::string ctx = path.string();
  NpzArchive z = read_npz(path);
  BodyModel b;
  b.source = ctx;
  const NpyArray& vt = need(z, "v_template", ctx);
  if (vt.shape.size() != 2 || vt.shape[1] != 3 || vt.shape[0] < 4) fail(Where{ctx, 0, "v_template"}, "expected shape (V, 3)");
  const size_t V = vt.shape[0];
  b.v_template = matrix(values(vt, "v_template", ctx, {V, 3}), Eigen::Index(V), 3);

  const NpyArray& f = need(z, "f", ctx);
  if (f.shape.size() != 2 || f.shape[1] != 3 || f.shape[0] == 0) fail(Where{ctx, 0, "f"}, "expected shape (F, 3)");
  std::vector<double> fv = values(f, "f", ctx, {f.shape[0], 3});
  b.faces.resize(Eigen::Index(f.shape[0]), 3);
  for (size_t i = 0; i < fv.size(); ++i) {
    if (fv[i] < 0 || fv[i] >= double(V) || fv[i] != std::floor(fv[i]))
      fail(Where{ctx, 0, "f"}, "face " + std::to_string(i / 3) + " names vertex " + std::to_string(fv[i]) + " of " + std::to_string(V));
    b.faces.data()[i] = int(fv[i]);
  }

  // The joint count decides the layout: the kintree names it, the weights
  // and the regressor must agree.
  const NpyArray& kt_array = need(z, "kintree_table", ctx);
  const int J = kt_array.shape.size() == 2 && kt_array.shape[0] == 2 ? int(kt_array.shape[1]) : 0;
  const BodyLayout* layout = body_layout_with_joints(J);
  if (!layout) fail(Where{ctx, 0, "kintree_table"}, "expected shape (2, J) with J = " + body_layout_joint_counts());
  b.family = layout->family;
  std::vector<double> kt = values(kt_array, "kintree_table", ctx, {2, size_t(J)});
  b.parents.assign(size_t(J), -1);
  for (int j = 0; j < J; ++j) {
    double p = kt[size_t(j)];
    int parent = (p < 0 || p >= 4294967295.0 - 0.5) ? -1 : int(p);
    if ((j == 0) != (parent < 0) || parent >= j)
      fail(Where{ctx, 0, "kintree_table"}, "joint " + std::to_string(j) + " has parent " + std::to_string(p) +
                                               " (expected the root first and every parent before its child)");
    if (J != kSmplJoints && parent != layout->parents[size_t(j)])
      fail(Where{ctx, 0, "kintree_table"}, "joint " + std::to_string(j) + " (" + layout->names[size_t(j)] + ") has parent " +
                                               std::to_string(parent) + ", " + layout->name + "'s is " +
                                               std::to_string(layout->parents[size_t(j)]));
    b.parents[size_t(j)] = parent;
  }

  b.weights = matrix(values(need(z, "weights", ctx), "weights", ctx, {V, size_t(J)}), Eigen::Index(V), J);
  for (Eigen::Index v = 0; v < b.weights.rows(); ++v)
    if (std::abs(b.weights.row(v).sum() - 1.0) > 1e-3)
      fail(Where{ctx, 0, "weights"}, "the weights of vertex " + std::to_string(v) + " sum to " + std::to_string(b.weights.row(v).sum()) + ", not 1");
  b.j_regressor = matrix(values(need(z, "J_regressor", ctx), "J_regressor", ctx, {size_t(J), V}), J, Eigen::Index(V));

  const NpyArray& sd = need(z, "shapedirs", ctx);
  if (sd.shape.size() != 3 || sd.shape[0] != V || sd.shape[1] != 3) fail(Where{ctx, 0, "shapedirs"}, "expected shape (V, 3, B)");
  const size_t stored = sd.shape[2];
  // SMPL-X keeps its expressions after its shapes (smplx's convention:
  // 300 + 100, or 10 + 10 in older files); only the shapes are read.
  const size_t B = b.family != BodyFamily::SmplX ? stored : stored >= 400 ? 300 : std::min<size_t>(stored, 10);
  {
    const MatrixXdR all = matrix(values(sd, "shapedirs", ctx, {V, 3, stored}), Eigen::Index(3 * V), Eigen::Index(stored));
    b.shapedirs = all.leftCols(Eigen::Index(B));
  }

  if (auto it = z.find("posedirs"); it != z.end()) {
    const size_t P = 9 * size_t(J - 1);
    b.posedirs = matrix(values(it->second, "posedirs", ctx, {V, 3, P}), Eigen::Index(3 * V), Eigen::Index(P));
  }
  if (auto it = z.find("shape_names"); it != z.end()) {
    std::string names = it->second.to_string(ctx + ": shape_names");
    size_t start = 0;
    while (start <= names.size()) {
      size_t comma = names.find(',', start);
      b.shape_names.push_back(names.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (b.shape_names.size() != B) b.shape_names.clear();
  }
  return b;
}

void write_body_npz(const std::filesystem::path& path, const BodyModel& b, bool compress) {
  const size_t V = size_t(b.vertices()), B = size_t(b.shapes());
  auto doubles = [](const MatrixXdR& m) { return std::vector<double>(m.data(), m.data() + m.size()); };
  NpzArchive z;
  z["v_template"] = npy_float64(doubles(b.v_template), {V, 3});
  z["f"] = npy_int32(std::vector<int32_t>(b.faces.data(), b.faces.data() + b.faces.size()), {size_t(b.faces.rows()), 3});
  const size_t J = size_t(b.joints());
  z["weights"] = npy_float64(doubles(b.weights), {V, J});
  z["J_regressor"] = npy_float64(doubles(b.j_regressor), {J, V});
  z["shapedirs"] = npy_float64(doubles(b.shapedirs), {V, 3, B});
  if (b.posedirs.size()) z["posedirs"] = npy_float64(doubles(b.posedirs), {V, 3, 9 * (J - 1)});
  std::vector<int32_t> kt(2 * J);
  for (size_t j = 0; j < J; ++j) {
    kt[j] = b.parents[j];
    kt[J + j] = int32_t(j);
  }
  z["kintree_table"] = npy_int32(kt, {2, J});
  if (!b.shape_names.empty()) {
    std::string names;
    for (auto& n : b.shape_names) names += (names.empty() ? "" : ",") + n;
    z["shape_names"] = npy_string(names);
  }
  write_npz(path, z, compress);
}

}  // namespace strider
