#include "body/amass.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "body/fit.h"
#include "core/error.h"
#include "core/npz.h"

namespace strider {

namespace {
Eigen::Matrix3d axis_angle(const double* v) {
  Eigen::Vector3d w(v[0], v[1], v[2]);
  double a = w.norm();
  return a < 1e-12 ? Eigen::Matrix3d::Identity() : Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}
}  // namespace

namespace {

// Where a file keeps its poses: AMASS's one `poses` array, or the root and
// body rotations apart (AMASS's SMPL-H/SMPL-X `root_orient` + `pose_body`,
// SMPL-X fitting tools' `global_orient` + `body_pose`).
struct PoseKeys {
  const char *poses, *root, *body, *trans;
};
constexpr PoseKeys kPoseKeys[] = {
    {"poses", nullptr, nullptr, "trans"},
    {nullptr, "root_orient", "pose_body", "trans"},
    {nullptr, "global_orient", "body_pose", "transl"},
    {nullptr, "global_orient", "body_pose", "trans"},
};

const PoseKeys* pose_keys_of(const NpzArchive& z) {
  for (const PoseKeys& k : kPoseKeys)
    if ((k.poses ? z.count(k.poses) : z.count(k.root) && z.count(k.body)) && z.count(k.trans)) return &k;
  return nullptr;
}

}  // namespace

bool is_amass_npz(const std::filesystem::path& path) {
  if (path.extension() != ".npz") return false;
  return pose_keys_of(read_npz(path)) != nullptr;
}

AmassMotion read_amass(const std::filesystem::path& path, const BodyModel& body) {
  const std::string ctx = path.string();
  NpzArchive z = read_npz(path);
  const PoseKeys* keys = pose_keys_of(z);
  if (!keys)
    fail(Where{ctx, 0, "poses"},
         "missing: an AMASS or SMPL .npz has poses and trans, root_orient + pose_body and trans, or global_orient + body_pose and transl");
  // Poses as (N, width) axis-angles, the root first: width 72 (SMPL), 156 or
  // 165 (SMPL-H/X in one array), or 66/72 from a root and a body part.
  std::vector<double> p;
  size_t n = 0, width = 0;
  if (keys->poses) {
    const NpyArray& poses = z.at(keys->poses);
    if (poses.shape.size() != 2 || (poses.shape[1] != 72 && poses.shape[1] != 156 && poses.shape[1] != 165) || poses.shape[0] < 1)
      fail(Where{ctx, 0, "poses"}, "expected shape (N, 72), (N, 156) or (N, 165)");
    n = poses.shape[0], width = poses.shape[1];
    p = poses.to_doubles(ctx + ": poses");
  } else {
    const NpyArray &root = z.at(keys->root), &rest = z.at(keys->body);
    if (root.shape.size() != 2 || root.shape[1] != 3 || root.shape[0] < 1) fail(Where{ctx, 0, keys->root}, "expected shape (N, 3)");
    n = root.shape[0];
    if (rest.shape.size() != 2 || rest.shape[0] != n || (rest.shape[1] != 63 && rest.shape[1] != 69))
      fail(Where{ctx, 0, keys->body}, "expected shape (N, 63) or (N, 69) with N = " + std::to_string(n));
    width = 3 + rest.shape[1];
    const std::vector<double> r = root.to_doubles(ctx + ": " + keys->root), b = rest.to_doubles(ctx + ": " + keys->body);
    p.resize(n * width);
    for (size_t f = 0; f < n; ++f) {
      std::copy(r.begin() + long(f * 3), r.begin() + long(f * 3 + 3), p.begin() + long(f * width));
      std::copy(b.begin() + long(f * (width - 3)), b.begin() + long((f + 1) * (width - 3)), p.begin() + long(f * width + 3));
    }
  }
  const NpyArray& trans = z.at(keys->trans);
  if (trans.shape != std::vector<size_t>{n, 3}) fail(Where{ctx, 0, keys->trans}, "expected shape (N, 3) with N = " + std::to_string(n));
  const char* rate_key = z.count("mocap_framerate") ? "mocap_framerate" : z.count("mocap_frame_rate") ? "mocap_frame_rate" : "fps";
  if (!z.count(rate_key))
    fail(Where{ctx, 0, "mocap_frame_rate"}, "missing: the frame rate (mocap_framerate, mocap_frame_rate or fps; add it with numpy)");
  std::vector<double> rate = z.at(rate_key).to_doubles(ctx + ": " + rate_key);
  if (rate.size() != 1 || !(rate[0] > 0 && rate[0] <= 1000)) fail(Where{ctx, 0, rate_key}, "expected a frame rate in (0, 1000]");
  std::vector<double> t = trans.to_doubles(ctx + ": " + keys->trans);
  for (double v : p)
    if (!std::isfinite(v)) fail(Where{ctx, 0, keys->poses ? keys->poses : keys->body}, "holds a value that is not finite");
  for (double v : t)
    if (!std::isfinite(v) || std::abs(v) > 1e4) fail(Where{ctx, 0, keys->trans}, "holds a value that is not finite or beyond 10 km");
  AmassMotion a;
  a.source_fps = rate[0];
  if (z.count("betas")) a.betas = z.at("betas").to_doubles(ctx + ": betas");
  if (a.betas.size() > 300) fail(Where{ctx, 0, "betas"}, "expected at most 300 shape coefficients");
  for (double b : a.betas)
    if (!std::isfinite(b) || std::abs(b) > 10) fail(Where{ctx, 0, "betas"}, "expected shape coefficients in [-10, 10]");

  // Source frames in strider's world.
  const Eigen::Matrix3d C = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector3d j0 = (body.j_regressor * body.v_template).row(0).transpose();
  const int joints = width == 72 ? kSmplJoints : 22;  // 66 and the SMPL-H/X widths: the 22 body joints
  std::vector<BodyPose> src(n);
  for (size_t f = 0; f < n; ++f) {
    for (int j = 0; j < joints; ++j) src[f].rotations[size_t(j)] = axis_angle(&p[f * width + size_t(j) * 3]);
    src[f].rotations[0] = C * src[f].rotations[0];
    Eigen::Vector3d tr(t[f * 3], t[f * 3 + 1], t[f * 3 + 2]);
    src[f].translation = C * (j0 + tr) - j0;  // the root joint lands at C·(J0 + trans)
  }
  // Resample to 60 fps.
  const double duration = double(n - 1) / a.source_fps;
  const int out = std::max(1, int(std::floor(duration * 60 + 1e-9)) + 1);
  for (int f = 0; f < out; ++f) {
    double s = std::min(double(f) / 60 * a.source_fps, double(n - 1));
    size_t i = size_t(std::floor(s));
    size_t k = std::min(i + 1, n - 1);
    double u = s - double(i);
    BodyPose q;
    for (int j = 0; j < kSmplJoints; ++j) {
      Eigen::Quaterniond qa(src[i].rotations[size_t(j)]), qb(src[k].rotations[size_t(j)]);
      q.rotations[size_t(j)] = qa.slerp(u, qb).toRotationMatrix();
    }
    q.translation = (1 - u) * src[i].translation + u * src[k].translation;
    a.poses.push_back(q);
  }
  return a;
}

void write_amass(const std::filesystem::path& path, const BodyModel& body, const std::vector<BodyPose>& poses,
                 const std::vector<double>& betas, double fps) {
  // The inverse of read_amass's frames: R_root = Cᵀ·R'_root, trans = Cᵀ·(J0 + t') − J0.
  const Eigen::Matrix3d Ct = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix().transpose();
  const Eigen::Vector3d j0 = (body.j_regressor * body.v_template).row(0).transpose();
  const size_t n = poses.size();
  std::vector<double> p(n * 72), t(n * 3);
  for (size_t f = 0; f < n; ++f) {
    for (int j = 0; j < kSmplJoints; ++j) {
      const Eigen::AngleAxisd aa(j == 0 ? Eigen::Matrix3d(Ct * poses[f].rotations[0]) : poses[f].rotations[size_t(j)]);
      const Eigen::Vector3d w = aa.angle() * aa.axis();
      for (int k = 0; k < 3; ++k) p[f * 72 + size_t(j) * 3 + size_t(k)] = w[k];
    }
    const Eigen::Vector3d tr = Ct * (j0 + poses[f].translation) - j0;
    for (int k = 0; k < 3; ++k) t[f * 3 + size_t(k)] = tr[k];
  }
  NpzArchive z;
  z["poses"] = npy_float64(p, {n, 72});
  z["trans"] = npy_float64(t, {n, 3});
  z["betas"] = npy_float64(betas, {betas.size()});
  z["mocap_framerate"] = npy_scalar(fps);
  write_npz(path, z, true);
}

std::vector<double> amass_betas_for(const BodyModel& body, const AmassMotion& a) {
  if (a.betas.size() == size_t(body.shapes())) return a.betas;
  return std::vector<double>(size_t(body.shapes()), 0.0);
}

JointMotion amass_joints(const BodyModel& body, const AmassMotion& a, const std::string& name) {
  JointMotion m;
  m.name = name;
  m.fps = 60;
  m.positions.resize(a.poses.size() * kJoints);
  BodyShape s = shape_body(body, amass_betas_for(body, a));
  PosedBody p;
  for (size_t f = 0; f < a.poses.size(); ++f) {
    pose_joints(body, s, a.poses[f], p);
    for (int t = 0; t < kJoints; ++t) {
      Eigen::Vector3d x = joint21_of(p, t);
      m.at(int(f), t) = Vec3(x.x(), x.y(), x.z());
    }
  }
  return m;
}

}  // namespace strider
