#include "body/amass.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>

#include "body/fit.h"
#include "core/error.h"
#include "motion/clip_checks.h"
#include "core/log.h"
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

namespace {

// The rotations a file holds: a name per joint (body/body_layouts.h) and
// (N, 3·names) axis-angles, root first; the family when the arrays say.
struct FilePoses {
  std::vector<std::string> names;
  std::optional<BodyFamily> family;
  size_t n = 0;
  std::vector<double> values;
};

std::vector<std::string> layout_names(BodyFamily family, int from, int to) {
  const auto& names = body_layout(family).names;
  return {names.begin() + from, names.begin() + to};
}

// `poses` (N, 72 | 156 | 165): a whole SMPL, SMPL+H or SMPL-X pose.
FilePoses whole_poses(const NpzArchive& z, const char* key, const std::string& ctx) {
  const NpyArray& poses = z.at(key);
  const BodyLayout* layout = poses.shape.size() == 2 && poses.shape[1] % 3 == 0 ? body_layout_with_joints(int(poses.shape[1] / 3)) : nullptr;
  if (!layout || poses.shape[0] < 1) fail(Where{ctx, 0, key}, "expected shape (N, 72), (N, 156) or (N, 165)");
  return {layout->names, layout->family, poses.shape[0], poses.to_doubles(ctx + ": " + key)};
}

// The rotations apart: a root and a body part, then the hands, jaw and eyes
// when the file has them, under AMASS's names or smplx's.
FilePoses split_poses(const NpzArchive& z, const PoseKeys& keys, const std::string& ctx) {
  const NpyArray &root = z.at(keys.root), &rest = z.at(keys.body);
  if (root.shape.size() != 2 || root.shape[1] != 3 || root.shape[0] < 1) fail(Where{ctx, 0, keys.root}, "expected shape (N, 3)");
  const size_t n = root.shape[0];
  if (rest.shape.size() != 2 || rest.shape[0] != n || (rest.shape[1] != 63 && rest.shape[1] != 69))
    fail(Where{ctx, 0, keys.body}, "expected shape (N, 63) or (N, 69) with N = " + std::to_string(n));
  struct Part { const char* key; std::vector<std::string> names; };
  std::vector<Part> parts = {{keys.root, layout_names(BodyFamily::Smpl, 0, 1)},
                             {keys.body, layout_names(BodyFamily::Smpl, 1, int(1 + rest.shape[1] / 3))}};
  FilePoses out;
  out.n = n;
  if (rest.shape[1] == 69) out.family = BodyFamily::Smpl;
  const bool amass = std::string(keys.root) == "root_orient";
  const std::vector<Part> extra = amass ? std::vector<Part>{{"pose_hand", layout_names(BodyFamily::SmplH, 22, 52)},
                                                            {"pose_jaw", layout_names(BodyFamily::SmplX, 22, 23)},
                                                            {"pose_eye", layout_names(BodyFamily::SmplX, 23, 25)}}
                                        : std::vector<Part>{{"left_hand_pose", layout_names(BodyFamily::SmplH, 22, 37)},
                                                            {"right_hand_pose", layout_names(BodyFamily::SmplH, 37, 52)},
                                                            {"jaw_pose", layout_names(BodyFamily::SmplX, 22, 23)},
                                                            {"leye_pose", layout_names(BodyFamily::SmplX, 23, 24)},
                                                            {"reye_pose", layout_names(BodyFamily::SmplX, 24, 25)}};
  bool hands = false, face = false;
  if (rest.shape[1] == 63)
    for (const Part& p : extra) {
      auto it = z.find(p.key);
      if (it == z.end()) continue;
      const size_t width = 3 * p.names.size();
      if (it->second.shape != std::vector<size_t>{n, width}) {
        // smplx's fitting tools often store hands as PCA coefficients, which
        // need the model's hand components: left out, and said so.
        if (p.names.size() == 15 && it->second.shape.size() == 2 && it->second.shape[0] == n) {
          log_warn(ctx + ": " + p.key + " holds " + std::to_string(it->second.shape[1]) +
                   " values a frame (PCA hand coefficients?), not 45 axis-angles: that hand is left unposed");
          continue;
        }
        fail(Where{ctx, 0, p.key}, "expected shape (N, " + std::to_string(width) + ") with N = " + std::to_string(n));
      }
      parts.push_back(p);
      (p.names.size() >= 15 ? hands : face) = true;
    }
  if (face) out.family = BodyFamily::SmplX;
  else if (hands) out.family = BodyFamily::SmplH;
  size_t width = 0;
  for (const Part& p : parts) width += 3 * p.names.size();
  out.values.resize(n * width);
  size_t at = 0;
  for (const Part& p : parts) {
    const size_t w = 3 * p.names.size();
    const std::vector<double> v = z.at(p.key).to_doubles(ctx + ": " + p.key);
    for (double x : v)
      if (!std::isfinite(x)) fail(Where{ctx, 0, p.key}, "holds a value that is not finite");
    for (size_t f = 0; f < n; ++f) std::copy(v.begin() + long(f * w), v.begin() + long((f + 1) * w), out.values.begin() + long(f * width + at));
    at += w;
    out.names.insert(out.names.end(), p.names.begin(), p.names.end());
  }
  return out;
}

// The file's betas if they are `body`'s. A SMPL, SMPL+H or SMPL-X model
// (no shape names) takes the betas of a file of its family, up to as many
// as it has shape directions (their first ones are the same space); a body
// of strider's own shape space (it names its shapes) takes exactly as many
// as it has, as strider writes them, and so does any body for a file that
// does not say its family.
std::vector<double> betas_for(const BodyModel& body, const std::vector<double>& betas, std::optional<BodyFamily> family) {
  const bool official = body.shape_names.empty() && family;
  const bool own = official ? *family == body.family && betas.size() <= size_t(body.shapes()) : betas.size() == size_t(body.shapes());
  std::vector<double> b = own ? betas : std::vector<double>{};
  b.resize(size_t(body.shapes()), 0.0);
  return b;
}

}  // namespace

AmassMotion read_amass(const std::filesystem::path& path, const BodyModel& body, double fps_if_missing) {
  const std::string ctx = path.string();
  NpzArchive z = read_npz(path);
  const PoseKeys* keys = pose_keys_of(z);
  if (!keys)
    fail(Where{ctx, 0, "poses"},
         "missing: an AMASS or SMPL .npz has poses and trans, root_orient + pose_body and trans, or global_orient + body_pose and transl");
  const FilePoses file = keys->poses ? whole_poses(z, keys->poses, ctx) : split_poses(z, *keys, ctx);
  const size_t n = file.n, width = 3 * file.names.size();
  const std::vector<double>& p = file.values;
  const NpyArray& trans = z.at(keys->trans);
  if (trans.shape != std::vector<size_t>{n, 3}) fail(Where{ctx, 0, keys->trans}, "expected shape (N, 3) with N = " + std::to_string(n));
  const char* rate_key = z.count("mocap_framerate") ? "mocap_framerate" : z.count("mocap_frame_rate") ? "mocap_frame_rate" : "fps";
  if (!z.count(rate_key) && fps_if_missing <= 0)
    fail(Where{ctx, 0, "mocap_frame_rate"},
         "missing: the frame rate (mocap_framerate, mocap_frame_rate or fps; add it with numpy, or give --array-fps)");
  std::vector<double> rate = z.count(rate_key) ? z.at(rate_key).to_doubles(ctx + ": " + rate_key) : std::vector<double>{fps_if_missing};
  if (rate.size() != 1 || !is_frame_rate(rate[0])) fail(Where{ctx, 0, rate_key}, "expected a frame rate in " STRIDER_FRAME_RATE_RANGE);
  std::vector<double> t = trans.to_doubles(ctx + ": " + keys->trans);
  for (double v : p)
    if (!std::isfinite(v)) fail(Where{ctx, 0, keys->poses ? keys->poses : keys->body}, "holds a value that is not finite");
  for (double v : t)
    if (!std::isfinite(v) || std::abs(v) > 1e4) fail(Where{ctx, 0, keys->trans}, "holds a value that is not finite or beyond 10 km");
  AmassMotion a;
  a.source_fps = rate[0];
  a.family = file.family;
  if (z.count("betas")) a.betas = z.at("betas").to_doubles(ctx + ": betas");
  if (a.betas.size() > 300) fail(Where{ctx, 0, "betas"}, "expected at most 300 shape coefficients");
  for (double b : a.betas)
    if (!std::isfinite(b) || std::abs(b) > 10) fail(Where{ctx, 0, "betas"}, "expected shape coefficients in [-10, 10]");

  // Source frames in strider's world.
  const Eigen::Matrix3d C = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  // The body's joints from the file's by name; the root lands at C·(J0(β) + trans).
  const std::vector<int> from = joints_by_name(file.names, body.layout());
  const Eigen::Vector3d j0 = shape_body(body, amass_betas_for(body, a)).joints[0];
  std::vector<BodyPose> src(n, BodyPose(body.joints()));
  for (size_t f = 0; f < n; ++f) {
    for (int j = 0; j < body.joints(); ++j)
      if (from[size_t(j)] >= 0) src[f].rotations[size_t(j)] = axis_angle(&p[f * width + size_t(from[size_t(j)]) * 3]);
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
    BodyPose q(body.joints());
    for (int j = 0; j < body.joints(); ++j) {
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
  // The inverse of read_amass's frames: R_root = Cᵀ·R'_root, trans = Cᵀ·(J0(β) + t') − J0(β).
  const Eigen::Matrix3d Ct = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix().transpose();
  const Eigen::Vector3d j0 = shape_body(body, betas_for(body, betas, body.family)).joints[0];  // as read_amass will shape it
  const size_t n = poses.size(), J = size_t(body.joints()), width = 3 * J;
  std::vector<double> p(n * width), t(n * 3);
  for (size_t f = 0; f < n; ++f) {
    for (size_t j = 0; j < J; ++j) {
      const Eigen::AngleAxisd aa(j == 0 ? Eigen::Matrix3d(Ct * poses[f].rotations[0]) : poses[f].rotations[j]);
      const Eigen::Vector3d w = aa.angle() * aa.axis();
      for (size_t k = 0; k < 3; ++k) p[f * width + j * 3 + k] = w[Eigen::Index(k)];
    }
    const Eigen::Vector3d tr = Ct * (j0 + poses[f].translation) - j0;
    for (int k = 0; k < 3; ++k) t[f * 3 + size_t(k)] = tr[k];
  }
  NpzArchive z;
  z["poses"] = npy_float64(p, {n, width});
  z["trans"] = npy_float64(t, {n, 3});
  z["betas"] = npy_float64(betas, {betas.size()});
  z["mocap_framerate"] = npy_scalar(fps);
  write_npz(path, z, true);
}

std::vector<double> amass_betas_for(const BodyModel& body, const AmassMotion& a) { return betas_for(body, a.betas, a.family); }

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
      Eigen::Vector3d x = joint21_of(body, p, t);
      m.at(int(f), t) = Vec3(x.x(), x.y(), x.z());
    }
  }
  return m;
}

}  // namespace strider
