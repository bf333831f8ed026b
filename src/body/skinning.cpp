#include "body/skinning.h"

#include "core/check.h"
#include "core/error.h"
#include "core/parallel.h"

namespace strider {
namespace {
// Vertices per task: fixed, so the split never depends on the thread count.
// A chunk is about 0.1 ms of work (a 9,000-vertex body skins in under 1 ms),
// so the loops are Chunks::Short: on a contended machine they run on the
// caller rather than wait at a join for a preempted worker (the body fit
// beside two busy processes took 1.3–1.6× longer on 2 threads than on 1).
constexpr long kVertexGrain = 1024;
}  // namespace

BodyShape shape_body(const BodyModel& b, const std::vector<double>& betas) {
  if (int(betas.size()) > b.shapes())
    fail(Where{b.source, 0, "betas"}, std::to_string(betas.size()) + " shape values given, the body has " + std::to_string(b.shapes()));
  BodyShape s;
  s.vertices = b.v_template;
  if (!betas.empty()) {
    Eigen::VectorXd beta = Eigen::VectorXd::Zero(b.shapes());
    for (size_t i = 0; i < betas.size(); ++i) beta[Eigen::Index(i)] = betas[i];
    Eigen::VectorXd d = b.shapedirs * beta;  // (3V)
    s.vertices += Eigen::Map<const MatrixXdR>(d.data(), b.vertices(), 3);
  }
  MatrixXdR j = b.j_regressor * s.vertices;
  s.joints.resize(size_t(b.joints()));
  for (int k = 0; k < b.joints(); ++k) s.joints[size_t(k)] = j.row(k).transpose();
  return s;
}

void pose_joints(const BodyModel& b, const BodyShape& s, const BodyPose& p, PosedBody& out) {
  const int J = b.joints();
  STRIDER_CHECK(int(p.rotations.size()) == J && int(s.joints.size()) == J, "a pose and shape of the body's joints");
  out.joints.resize(size_t(J));
  out.global_rotations.resize(size_t(J));
  for (int j = 0; j < J; ++j) {
    const int parent = b.parents[size_t(j)];
    if (parent < 0) {
      out.global_rotations[size_t(j)] = p.rotations[size_t(j)];
      out.joints[size_t(j)] = s.joints[size_t(j)] + p.translation;
    } else {
      out.global_rotations[size_t(j)] = out.global_rotations[size_t(parent)] * p.rotations[size_t(j)];
      out.joints[size_t(j)] =
          out.joints[size_t(parent)] + out.global_rotations[size_t(parent)] * (s.joints[size_t(j)] - s.joints[size_t(parent)]);
    }
  }
}

void pose_body(const BodyModel& b, const BodyShape& s, const BodyPose& p, PosedBody& out) {
  pose_joints(b, s, p, out);
  // A_j maps a rest-pose point to its posed place if it moved rigidly with joint j.
  const int J = b.joints();
  std::vector<Eigen::Matrix3d> rot(static_cast<size_t>(J));
  std::vector<Eigen::Vector3d> trans(static_cast<size_t>(J));
  for (int j = 0; j < J; ++j) {
    rot[size_t(j)] = out.global_rotations[size_t(j)];
    trans[size_t(j)] = out.joints[size_t(j)] - rot[size_t(j)] * s.joints[size_t(j)];
  }
  const int n = b.vertices();
  MatrixXdR rest = s.vertices;
  if (b.posedirs.size()) {
    Eigen::VectorXd feature(9 * (J - 1));
    for (int j = 1; j < J; ++j) {
      Eigen::Matrix3d d = p.rotations[size_t(j)] - Eigen::Matrix3d::Identity();
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) feature[(j - 1) * 9 + r * 3 + c] = d(r, c);
    }
    Eigen::VectorXd offs = b.posedirs * feature;
    rest += Eigen::Map<const MatrixXdR>(offs.data(), n, 3);
  }
  out.vertices.resize(n, 3);
  parallel_for(n, kVertexGrain, [&](long v0, long v1) {
    for (int v = int(v0); v < int(v1); ++v) {
      Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
      Eigen::Vector3d t = Eigen::Vector3d::Zero();
      for (int j = 0; j < J; ++j) {
        const double w = b.weights(v, j);
        if (w == 0) continue;
        m += w * rot[size_t(j)];
        t += w * trans[size_t(j)];
      }
      out.vertices.row(v) = (m * rest.row(v).transpose() + t).transpose();
    }
  }, Chunks::Short);
  vertex_normals(out.vertices, b.faces, out.normals);
}

void vertex_normals(const MatrixXdR& v, const Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>& f, MatrixXdR& n) {
  n = MatrixXdR::Zero(v.rows(), 3);
  // Serial accumulation keeps the sums in one order (deterministic); it is
  // a small part of the cost next to skinning.
  for (Eigen::Index i = 0; i < f.rows(); ++i) {
    Eigen::Vector3d a = v.row(f(i, 0)), b = v.row(f(i, 1)), c = v.row(f(i, 2));
    Eigen::Vector3d area2 = (b - a).cross(c - a);  // length = twice the area
    for (int k = 0; k < 3; ++k) n.row(f(i, k)) += area2.transpose();
  }
  parallel_for(long(v.rows()), kVertexGrain, [&](long i0, long i1) {
    for (Eigen::Index i = i0; i < i1; ++i) {
      double len = n.row(i).norm();
      if (len > 0) n.row(i) /= len;
    }
  }, Chunks::Short);
}

}  // namespace strider
