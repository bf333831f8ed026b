#include "body/amass.h"

#include <Eigen/Geometry>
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

bool is_amass_npz(const std::filesystem::path& path) {
  if (path.extension() != ".npz") return false;
  NpzArchive z = read_npz(path);
  return z.count("poses") && z.count("trans");
}

AmassMotion read_amass(const std::filesystem::path& path, const BodyModel& body) {
  const std::string ctx = path.string();
  NpzArchive z = read_npz(path);
  auto need = [&](const char* key) -> const NpyArray& {
    auto it = z.find(key);
    if (it == z.end()) fail(Where{ctx, 0, key}, "missing (an AMASS .npz has poses, trans and mocap_framerate)");
    return it->second;
  };
  const NpyArray& poses = need("poses");
  if (poses.shape.size() != 2 || (poses.shape[1] != 72 && poses.shape[1] != 156 && poses.shape[1] != 165) || poses.shape[0] < 1)
    fail(Where{ctx, 0, "poses"}, "expected shape (N, 72), (N, 156) or (N, 165)");
  const size_t n = poses.shape[0], width = poses.shape[1];
  const NpyArray& trans = need("trans");
  if (trans.shape != std::vector<size_t>{n, 3}) fail(Where{ctx, 0, "trans"}, "expected shape (N, 3) with N = " + std::to_string(n));
  const char* rate_key = z.count("mocap_framerate") ? "mocap_framerate" : "mocap_frame_rate";
  std::vector<double> rate = need(rate_key).to_doubles(ctx + ": " + rate_key);
  if (rate.size() != 1 || !(rate[0] > 0 && rate[0] <= 1000)) fail(Where{ctx, 0, rate_key}, "expected a frame rate in (0, 1000]");
  std::vector<double> p = poses.to_doubles(ctx + ": poses"), t = trans.to_doubles(ctx + ": trans");
  for (double v : p)
    if (!std::isfinite(v)) fail(Where{ctx, 0, "poses"}, "holds a value that is not finite");
  for (double v : t)
    if (!std::isfinite(v) || std::abs(v) > 1e4) fail(Where{ctx, 0, "trans"}, "holds a value that is not finite or beyond 10 km");
  AmassMotion a;
  a.source_fps = rate[0];
  if (z.count("betas")) a.betas = z.at("betas").to_doubles(ctx + ": betas");

  // Source frames in strider's world.
  const Eigen::Matrix3d C = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector3d j0 = (body.j_regressor * body.v_template).row(0).transpose();
  const int joints = width == 72 ? kSmplJoints : 22;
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

JointMotion amass_joints(const BodyModel& body, const AmassMotion& a, const std::string& name) {
  JointMotion m;
  m.name = name;
  m.fps = 60;
  m.positions.resize(a.poses.size() * kJoints);
  BodyShape s = shape_body(body, {});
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
