#include "body/fit.h"

#include "core/math.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>

#include "body/smpl_core.h"
#include "body/sole_contact.h"
#include "core/check.h"
#include "core/error.h"

namespace strider {

const std::array<int, kJoints> kSmplOf21 = {kPelvis, kLHipS, kLKneeS, kLAnkleS, kLFoot, kRHipS, kRKneeS,
                                            kRAnkleS, kRFoot, kSpine1, kSpine3, kNeckS, kHeadS, kLShoulderS,
                                            kLElbowS, kLWristS, -1, kRShoulderS, kRElbowS, kRWristS, -1};

Eigen::Vector3d joint21_of(const BodyModel& b, const PosedBody& p, int t) {
  const int j = kSmplOf21[size_t(t)];
  if (j >= 0) return p.joints[size_t(j)];
  const int hand = b.layout().hand[t == kLHandTip ? 0 : 1], wrist = t == kLHandTip ? kLWristS : kRWristS;
  return p.joints[size_t(hand)] + (p.joints[size_t(hand)] - p.joints[size_t(wrist)]);
}

namespace {

using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;

V3 target(const JointMotion& m, int frame, int j) {
  const Vec3& p = m.at(frame, j);
  return V3(p.x, p.y, p.z);
}

// Bones with a target at both ends: (SMPL a, SMPL b, 21 a, 21 b).
struct Bone { int sa, sb, ta, tb; };
const Bone kBones[] = {
    {kLHipS, kLKneeS, kLHip, kLKnee},        {kLKneeS, kLAnkleS, kLKnee, kLAnkle},  {kLAnkleS, kLFoot, kLAnkle, kLToe},
    {kRHipS, kRKneeS, kRHip, kRKnee},        {kRKneeS, kRAnkleS, kRKnee, kRAnkle},  {kRAnkleS, kRFoot, kRAnkle, kRToe},
    {kLShoulderS, kLElbowS, kLShoulder, kLElbow}, {kLElbowS, kLWristS, kLElbow, kLWrist},
    {kRShoulderS, kRElbowS, kRShoulder, kRElbow}, {kRElbowS, kRWristS, kRElbow, kRWrist},
    {kLHipS, kRHipS, kLHip, kRHip},          {kLShoulderS, kRShoulderS, kLShoulder, kRShoulder},
    {kPelvis, kSpine1, kHips, kLowerBack},   {kSpine1, kSpine3, kLowerBack, kSpine},
    {kSpine3, kNeckS, kSpine, kNeck},        {kNeckS, kHeadS, kNeck, kHead}};

// Rotation taking unit vector a onto unit vector b by the shortest arc.
M3 swing(const V3& a, const V3& b) {
  return Eigen::Quaterniond::FromTwoVectors(a, b).toRotationMatrix();
}

// An orthonormal frame from a primary direction (y) and a secondary one (x), as columns x, y, z.
M3 frame_of(const V3& x_hint, const V3& y) {
  V3 yy = y.normalized();
  V3 zz = x_hint.cross(yy).normalized();
  V3 xx = yy.cross(zz);
  M3 f;
  f.col(0) = xx;
  f.col(1) = yy;
  f.col(2) = zz;
  return f;
}

}  // namespace

std::vector<double> fit_shape(const BodyModel& b, const JointMotion& m) {
  STRIDER_CHECK(b.joints() == kSmplJoints, "fit_shape takes a 24-joint body (smpl_core)");
  const int B = b.shapes();
  if (B == 0 || m.frames() == 0) return {};
  // Joints are linear in β: J(β) = J0 + D·β.
  Eigen::MatrixXd j0 = b.j_regressor * b.v_template;  // (24, 3)
  Eigen::MatrixXd D(3 * kSmplJoints, B);
  for (int k = 0; k < B; ++k) {
    Eigen::VectorXd col = b.shapedirs.col(k);
    MatrixXdR dv = Eigen::Map<const MatrixXdR>(col.data(), b.vertices(), 3);
    Eigen::MatrixXd dj = b.j_regressor * dv;
    for (int j = 0; j < kSmplJoints; ++j)
      for (int c = 0; c < 3; ++c) D(3 * j + c, k) = dj(j, c);
  }
  const int nb = int(std::size(kBones));
  Eigen::VectorXd want(nb);
  for (int i = 0; i < nb; ++i) {
    double sum = 0;
    for (int f = 0; f < m.frames(); ++f) sum += (target(m, f, kBones[i].tb) - target(m, f, kBones[i].ta)).norm();
    want[i] = sum / m.frames();
  }
  Eigen::VectorXd beta = Eigen::VectorXd::Zero(B);
  // A pull toward the mean body: one unit of β costs as much as 3 mm of bone
  // length error, scaled up for shapes that move the surface much more than
  // the joints (girth, belly: bone lengths do not decide them); β stays
  // within ±3, where linear shapes stay plausible.
  Eigen::VectorXd ridge(B);
  for (int k = 0; k < B; ++k) {
    double surface = b.shapedirs.col(k).norm() / std::sqrt(double(b.vertices()));
    double joints = D.col(k).norm() / std::sqrt(double(kSmplJoints));
    double ratio = surface / std::max(joints, 1e-9);
    ridge[k] = 1e-5 * ratio * ratio;
  }
  for (int it = 0; it < 8; ++it) {
    Eigen::VectorXd r(nb);
    Eigen::MatrixXd Jac(nb, B);
    for (int i = 0; i < nb; ++i) {
      auto joint = [&](int s) { return V3(j0.row(s).transpose() + D.middleRows(3 * s, 3) * beta); };
      V3 d = joint(kBones[i].sb) - joint(kBones[i].sa);
      double len = d.norm();
      r[i] = len - want[i];
      Jac.row(i) = (d / len).transpose() * (D.middleRows(3 * kBones[i].sb, 3) - D.middleRows(3 * kBones[i].sa, 3));
    }
    Eigen::MatrixXd A = Jac.transpose() * Jac + Eigen::MatrixXd(ridge.asDiagonal());
    Eigen::VectorXd step = A.ldlt().solve(-(Jac.transpose() * r + ridge.cwiseProduct(beta)));
    beta = (beta + step).cwiseMax(-3.0).cwiseMin(3.0);
    if (step.norm() < 1e-10) break;
  }
  return std::vector<double>(beta.data(), beta.data() + B);
}

// Twist of a limb's root (shoulder or hip) about its bone so the limb's
// hinge (elbow, knee) lies across the plane the targets bend in. A swing
// alone leaves the twist to chance: the joints still land, but the elbow or
// knee then bends about the wrong axis and the skin twists. `rest_hinge`
// is the hinge in the rest pose, signed by anatomy (a flexed limb bends
// towards its flexion side); `bend` = (bone) × (next bone) from the targets;
// `fallback` is the hinge to keep when the limb is nearly straight and the
// plane is undefined. Between 6° and 17° of bend the two blend smoothly.
M3 twist_to_bend_plane(const M3& G, const V3& rest_hinge, const V3& bone, const V3& next, const V3& fallback) {
  const V3 d = bone.normalized();
  auto across = [&](const V3& v) { return V3(v - d * d.dot(v)); };
  const V3 bend = d.cross(next.normalized());
  const double w = smoothstep((bend.norm() - 0.1) / 0.2);
  V3 want = across(w * (bend.norm() > 1e-9 ? V3(bend.normalized()) : V3::Zero()) + (1 - w) * across(fallback).normalized());
  V3 have = across(G * rest_hinge);
  if (want.norm() < 1e-6 || have.norm() < 1e-6) return G;
  want.normalize(), have.normalize();
  const double angle = std::atan2(d.dot(have.cross(want)), have.dot(want));
  return Eigen::AngleAxisd(angle, d).toRotationMatrix() * G;
}

BodyPose fit_pose(const BodyModel& b, const BodyShape& s, const JointMotion& m, int frame) {
  STRIDER_CHECK(b.joints() == kSmplJoints, "fit_pose takes a 24-joint body (smpl_core)");
  BodyPose pose;
  std::array<M3, kSmplJoints> G;
  auto T = [&](int j) { return target(m, frame, j); };
  auto J = [&](int j) { return s.joints[size_t(j)]; };
  // Root: hip line (left) and the spine (up), in the motion and in the rest pose.
  M3 rest = frame_of(J(kLHipS) - J(kRHipS), J(kSpine1) - J(kPelvis));
  M3 now = frame_of(T(kLHip) - T(kRHip), T(kLowerBack) - T(kHips));
  G[kPelvis] = now * rest.transpose();
  // Place the pelvis so the centroid of pelvis and hips meets the targets'
  // centroid: mocap roots sit on the hip line, SMPL's pelvis above it.
  V3 rest_mid = (J(kPelvis) + J(kLHipS) + J(kRHipS)) / 3, target_mid = (T(kHips) + T(kLHip) + T(kRHip)) / 3;
  V3 pelvis = target_mid + G[kPelvis] * (J(kPelvis) - rest_mid);
  pose.translation = pelvis - J(kPelvis);
  // Posed joint positions as we go (for bones whose start has no target).
  std::array<V3, kSmplJoints> P;
  P[kPelvis] = pelvis;
  // Target for each SMPL joint where there is one.
  std::array<int, kSmplJoints> of;
  of.fill(-1);
  for (int t = 0; t < kJoints; ++t)
    if (kSmplOf21[size_t(t)] >= 0) of[size_t(kSmplOf21[size_t(t)])] = t;
  for (int j = 1; j < kSmplJoints; ++j) {
    const int parent = b.parents[size_t(j)];
    P[size_t(j)] = P[size_t(parent)] + G[size_t(parent)] * (J(j) - J(parent));
    // The child this joint's bone aims at, and where that child should be.
    int child = -1;
    V3 aim;
    switch (j) {
      case kSpine1: child = kSpine3; aim = T(kSpine); break;  // spine1 and spine2 turn as one toward spine3
      case kSpine2: child = -1; break;
      case kSpine3: child = kNeckS; aim = T(kNeck); break;
      case kLHand: case kRHand: child = -1; break;
      default:
        for (int c = j + 1; c < kSmplJoints; ++c)
          if (b.parents[size_t(c)] == j && of[size_t(c)] >= 0) {
            child = c;
            aim = T(of[size_t(c)]);
            break;
          }
    }
    if (j == kLWristS || j == kRWristS) {  // aim the hand at the hand tip
      child = j == kLWristS ? kLHand : kRHand;
      aim = T(j == kLWristS ? kLHandTip : kRHandTip);
    }
    if (j == kLCollar || j == kRCollar) {
      child = j == kLCollar ? kLShoulderS : kRShoulderS;
      aim = T(j == kLCollar ? kLShoulder : kRShoulder);
    }
    if (child < 0) {
      G[size_t(j)] = G[size_t(parent)];
      continue;
    }
    V3 from = G[size_t(parent)] * (J(child) - J(j));  // the bone as the parent's frame carries it
    V3 to = aim - P[size_t(j)];
    if (from.norm() < 1e-9 || to.norm() < 1e-9) {
      G[size_t(j)] = G[size_t(parent)];
      continue;
    }
    G[size_t(j)] = swing(from.normalized(), to.normalized()) * G[size_t(parent)];
    if (j == kLShoulderS || j == kRShoulderS || j == kLHipS || j == kRHipS) {
      const bool arm = j == kLShoulderS || j == kRShoulderS;
      const int mid = of[size_t(child)];  // elbow or knee (21-joint index)
      const int end = arm ? (j == kLShoulderS ? kLWrist : kRWrist) : (j == kLHipS ? kLAnkle : kRAnkle);
      // Elbows flex towards the front (+z in the rest pose), knees towards the back.
      const V3 rest_hinge = (J(child) - J(j)).cross(V3(0, 0, arm ? 1 : -1)).normalized();
      // Nearly straight: an arm keeps the swing's twist, a leg its knee hinge as the pelvis (the hip line) carries it.
      const V3 fallback = arm ? V3(G[size_t(j)] * rest_hinge) : V3(G[kPelvis] * rest_hinge);
      G[size_t(j)] = twist_to_bend_plane(G[size_t(j)], rest_hinge, to, T(end) - T(mid), fallback);
    }
    if (j == kSpine3) {
      // Twist about the spine so the shoulder line matches too.
      M3 r = frame_of(J(kLShoulderS) - J(kRShoulderS), J(kNeckS) - J(kSpine3));
      M3 n = frame_of(T(kLShoulder) - T(kRShoulder), T(kNeck) - P[size_t(j)]);
      G[size_t(j)] = n * r.transpose();
    }
  }
  for (int j = 0; j < kSmplJoints; ++j) {
    const int parent = b.parents[size_t(j)];
    pose.rotations[size_t(j)] = parent < 0 ? G[size_t(j)] : M3(G[size_t(parent)].transpose() * G[size_t(j)]);
  }
  refine_pose(b, s, m, frame, pose, zero_offsets());
  return pose;
}

MarkerOffsets zero_offsets() {
  MarkerOffsets o;
  o.fill(Eigen::Vector3d::Zero());
  return o;
}

void refine_pose(const BodyModel& b, const BodyShape& s, const JointMotion& m, int frame, BodyPose& pose,
                 const MarkerOffsets& offsets, int iterations) {
  // Levenberg–Marquardt on R_j ← R_j·exp([δ_j]) and the translation, with
  // residuals the fitted joints minus their targets (hand tips excepted).
  // The damping keeps what the targets do not decide (twists) where the
  // swing initialization put it.
  std::vector<std::pair<int, int>> pairs;  // (SMPL joint, 21 joint)
  for (int t = 0; t < kJoints; ++t)
    if (kSmplOf21[size_t(t)] >= 0) pairs.push_back({kSmplOf21[size_t(t)], t});
  const int R = 3 * int(pairs.size()), P = 3 * kSmplJoints + 3;
  // The Jacobian takes P + 1 residuals per iteration: they reuse one posed
  // body, one perturbed pose and one step, so the loop allocates nothing.
  PosedBody posed;
  auto residual = [&](const BodyPose& p, Eigen::VectorXd& r) {
    pose_joints(b, s, p, posed);
    r.resize(R);
    for (size_t i = 0; i < pairs.size(); ++i) {
      const int j = pairs[i].first, t = pairs[i].second;
      r.segment<3>(3 * Eigen::Index(i)) = posed.joints[size_t(j)] + posed.global_rotations[size_t(j)] * offsets[size_t(t)] - target(m, frame, t);
    }
  };
  auto apply = [&](const BodyPose& p, const Eigen::VectorXd& d, BodyPose& q) {
    q = p;
    for (int j = 0; j < kSmplJoints; ++j) {
      V3 w = d.segment<3>(3 * j);
      if (w.norm() > 0) q.rotations[size_t(j)] = p.rotations[size_t(j)] * Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
    }
    q.translation += d.tail<3>();
  };
  double lambda = 1e-3;
  Eigen::VectorXd r, r2;
  residual(pose, r);
  Eigen::MatrixXd Jac(R, P);
  Eigen::VectorXd d = Eigen::VectorXd::Zero(P);
  BodyPose next = pose;
  for (int it = 0; it < iterations; ++it) {
    const double h = 1e-6;
    for (int k = 0; k < P; ++k) {
      d[k] = h;
      apply(pose, d, next);
      d[k] = 0;
      residual(next, r2);
      Jac.col(k) = (r2 - r) / h;
    }
    Eigen::MatrixXd A = Jac.transpose() * Jac;
    A.diagonal().array() += lambda;
    const Eigen::VectorXd step = A.ldlt().solve(-Jac.transpose() * r);
    apply(pose, step, next);
    residual(next, r2);
    if (r2.squaredNorm() < r.squaredNorm()) {
      pose = next;
      r = r2;
      lambda = std::max(lambda * 0.3, 1e-6);
    } else {
      lambda *= 10;
    }
  }
}

// Gaussian smoothing (σ in frames) of every joint's local rotation and of
// the translation over time: quaternions sign-aligned to their neighbours,
// weighted, renormalized. The fit follows each frame's targets on its own;
// this removes the frame-to-frame jitter of what the targets leave open.
void smooth_poses(std::vector<BodyPose>& poses, double sigma) {
  const int n = int(poses.size()), radius = int(std::ceil(3 * sigma));
  if (n < 3 || sigma <= 0) return;
  std::vector<double> w(static_cast<size_t>(2 * radius + 1));
  for (int d = -radius; d <= radius; ++d) w[size_t(d + radius)] = std::exp(-0.5 * d * d / (sigma * sigma));
  const std::vector<BodyPose> in = poses;
  for (size_t j = 0; j < in[0].rotations.size(); ++j) {
    std::vector<Eigen::Quaterniond> q(static_cast<size_t>(n));
    for (int f = 0; f < n; ++f) {
      q[size_t(f)] = Eigen::Quaterniond(in[size_t(f)].rotations[j]);
      if (f > 0 && q[size_t(f)].dot(q[size_t(f - 1)]) < 0) q[size_t(f)].coeffs() *= -1;
    }
    for (int f = 0; f < n; ++f) {
      Eigen::Vector4d sum = Eigen::Vector4d::Zero();
      for (int d = -radius; d <= radius; ++d) sum += w[size_t(d + radius)] * q[size_t(std::clamp(f + d, 0, n - 1))].coeffs();
      Eigen::Quaterniond r;
      r.coeffs() = sum.normalized();
      poses[size_t(f)].rotations[j] = r.toRotationMatrix();
    }
  }
  for (int f = 0; f < n; ++f) {
    V3 sum = V3::Zero();
    double wsum = 0;
    for (int d = -radius; d <= radius; ++d) {
      sum += w[size_t(d + radius)] * in[size_t(std::clamp(f + d, 0, n - 1))].translation;
      wsum += w[size_t(d + radius)];
    }
    poses[size_t(f)].translation = sum / wsum;
  }
}

namespace {
// A smoothed frame may sit this much (m) beyond twice its own fit's error.
constexpr double kSmoothingSlackM = 0.02;

// The largest distance (m) of frame f's markers from their targets.
double max_marker_error(const BodyModel& b, const BodyShape& s, const JointMotion& m, int f, const BodyPose& pose,
                        const MarkerOffsets& offsets, PosedBody& posed) {
  pose_joints(b, s, pose, posed);
  double worst = 0;
  for (int t = 0; t < kJoints; ++t) {
    const int j = kSmplOf21[size_t(t)];
    if (j >= 0) worst = std::max(worst, (posed.joints[size_t(j)] + posed.global_rotations[size_t(j)] * offsets[size_t(t)] - target(m, f, t)).norm());
  }
  return worst;
}
}  // namespace

BodyFit fit_body(const BodyModel& b, const JointMotion& m, bool markers, const std::vector<double>* fixed_betas,
                 const FitOptions& options) {
  if (b.joints() != kSmplJoints) {  // a SMPL+H or SMPL-X body: fit the SMPL body inside it
    BodyFit fit = fit_body(smpl_core(b), m, markers, fixed_betas, options);
    for (BodyPose& p : fit.poses) p = pose_from_core(b, p);
    return fit;
  }
  BodyFit fit;
  fit.betas = fixed_betas ? *fixed_betas : fit_shape(b, m);
  BodyShape s = shape_body(b, fit.betas);
  PosedBody posed;
  for (int f = 0; f < m.frames(); ++f) fit.poses.push_back(fit_pose(b, s, m, f));
  for (int round = 0; markers && round < 3; ++round) {
    // Offsets: the mean of each target in its joint's frame, over the sequence.
    MarkerOffsets sum = zero_offsets();
    for (int f = 0; f < m.frames(); ++f) {
      pose_joints(b, s, fit.poses[size_t(f)], posed);
      for (int t = 0; t < kJoints; ++t) {
        const int j = kSmplOf21[size_t(t)];
        if (j >= 0) sum[size_t(t)] += posed.global_rotations[size_t(j)].transpose() * (target(m, f, t) - posed.joints[size_t(j)]);
      }
    }
    for (auto& o : sum) o /= double(m.frames());
    fit.offsets = sum;
    for (int f = 0; f < m.frames(); ++f) refine_pose(b, s, m, f, fit.poses[size_t(f)], fit.offsets, 3);
  }
  if (options.smooth_sigma > 0) {
    // Smooth over time, then pull each frame back onto its targets: the
    // refinement restores planted feet (a smoothing alone undid the foot
    // locking) while its damping keeps the smoothed twists.
    const std::vector<BodyPose> unsmoothed = fit.poses;
    smooth_poses(fit.poses, options.smooth_sigma);
    for (int f = 0; f < m.frames(); ++f) {
      refine_pose(b, s, m, f, fit.poses[size_t(f)], fit.offsets, options.refine_after_smoothing);
      // Where a joint's fitted rotation jumps between neighbouring frames (an
      // undetermined twist that flipped), the average of the two sides is
      // neither, and the refinement cannot walk back: on the demo's stop the
      // upper body folded over for two frames, 44 cm off (docs/body.md). Such
      // a frame keeps its own fit.
      const double before = max_marker_error(b, s, m, f, unsmoothed[size_t(f)], fit.offsets, posed);
      if (max_marker_error(b, s, m, f, fit.poses[size_t(f)], fit.offsets, posed) > 2 * before + kSmoothingSlackM)
        fit.poses[size_t(f)] = unsmoothed[size_t(f)];
    }
  }
  double total = 0;
  long n = 0;
  for (int f = 0; f < m.frames(); ++f) {
    pose_joints(b, s, fit.poses[size_t(f)], posed);
    for (int t = 0; t < kJoints; ++t) {
      const int j = kSmplOf21[size_t(t)];
      if (j < 0) continue;
      V3 marker = posed.joints[size_t(j)] + posed.global_rotations[size_t(j)] * fit.offsets[size_t(t)];
      double e = (marker - target(m, f, t)).norm();
      total += e;
      fit.max_error_m = std::max(fit.max_error_m, e);
      ++n;
    }
  }
  fit.mean_error_m = n ? total / n : 0;
  if (options.soles_on_floor)
    for (double e : rest_soles_on_floor(b, s, m, fit.poses)) fit.floor_shift_max_m = std::max(fit.floor_shift_max_m, std::abs(e));
  return fit;
}

}  // namespace strider
