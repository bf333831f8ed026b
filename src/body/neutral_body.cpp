#include "body/neutral_body.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "body/surface_mesh.h"
#include "core/error.h"
#include "core/math.h"

namespace strider {

namespace {

using V3 = Eigen::Vector3d;

// Polynomial smooth minimum (cubic), blend width k.
double smin(double a, double b, double k) {
  double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * h * k / 6.0;
}

double capsule(const V3& p, const V3& a, const V3& b, double ra, double rb) {
  V3 ab = b - a;
  double h = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + h * ab)).norm() - (ra + h * (rb - ra));
}

double ellipsoid(const V3& p, const V3& c, const V3& r) {
  V3 q = (p - c).cwiseQuotient(r);
  double k0 = q.norm(), k1 = (p - c).cwiseQuotient(r.cwiseProduct(r)).norm();
  return k1 > 0 ? k0 * (k0 - 1.0) / k1 : -r.minCoeff();
}

V3 closest_on_segment(const V3& p, const V3& a, const V3& b) {
  V3 ab = b - a;
  double h = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return a + h * ab;
}

struct Frame {  // the body's landmarks for height H
  double H, hip_y, knee_y, ankle_y, shoulder_y, chin_y, hip_x, shoulder_x, pelvis_y, ankle_z, foot;
  std::array<V3, kSmplJoints> j;
  std::array<V3, kSmplJoints> bone_end;  // each joint's bone: j[i] → bone_end[i]
};

Frame landmarks(double H) {
  Frame f;
  f.H = H;
  f.hip_y = 0.530 * H;
  f.knee_y = 0.285 * H;
  f.ankle_y = 0.039 * H;
  f.shoulder_y = 0.818 * H;
  f.chin_y = 0.870 * H;
  f.hip_x = 0.191 * H * 0.26;       // hip joint centres inside the hip breadth
  f.shoulder_x = 0.259 * H / 2 * 0.85;  // glenohumeral centres inside the biacromial width
  f.pelvis_y = f.hip_y + 0.0235 * H;
  f.ankle_z = -0.012 * H;
  f.foot = 0.152 * H;
  const double upper = 0.186 * H, fore = 0.146 * H, hand = 0.108 * H, arm_z = -0.01 * H;
  auto& j = f.j;
  j[kPelvis] = {0, f.pelvis_y, 0};
  j[kSpine1] = {0, f.pelvis_y + 0.065 * H, -0.006 * H};
  j[kSpine2] = {0, j[kSpine1].y() + 0.075 * H, -0.004 * H};
  j[kSpine3] = {0, j[kSpine2].y() + 0.033 * H, 0};
  j[kNeckS] = {0, f.shoulder_y + 0.035 * H, -0.008 * H};
  j[kHeadS] = {0, f.chin_y + 0.01 * H, 0.005 * H};
  for (int side = 0; side < 2; ++side) {
    const double sx = side == 0 ? 1 : -1;  // +X is the character's left
    const int o = side;
    j[kLHipS + o] = {sx * f.hip_x, f.hip_y, 0};
    j[kLKneeS + o] = {sx * f.hip_x * 0.95, f.knee_y, 0.003 * H};
    j[kLAnkleS + o] = {sx * f.hip_x * 0.95, f.ankle_y, f.ankle_z};
    j[kLFoot + o] = {sx * f.hip_x, 0.012 * H, f.ankle_z + f.foot * 0.5};
    j[kLCollar + o] = {sx * 0.04 * H, f.shoulder_y + 0.012 * H, -0.006 * H};
    j[kLShoulderS + o] = {sx * f.shoulder_x, f.shoulder_y, arm_z};
    j[kLElbowS + o] = {sx * (f.shoulder_x + upper), f.shoulder_y, arm_z};
    j[kLWristS + o] = {sx * (f.shoulder_x + upper + fore), f.shoulder_y, arm_z};
    j[kLHand + o] = {sx * (f.shoulder_x + upper + fore + 0.45 * hand), f.shoulder_y, arm_z};
    f.bone_end[kLFoot + o] = {sx * f.hip_x * 1.05, 0.01 * H, f.ankle_z + f.foot * 0.78};
    f.bone_end[kLHand + o] = {sx * (f.shoulder_x + upper + fore + hand), f.shoulder_y, arm_z};
  }
  // Bones: from each joint to the child that continues it.
  const std::array<int, kSmplJoints> next = {kSpine1, kLKneeS, kRKneeS, kSpine2, kLAnkleS, kRAnkleS, kSpine3, kLFoot,
                                             kRFoot,  kNeckS,   -1,     -1,      kHeadS,   kLShoulderS, kRShoulderS, -1,
                                             kLElbowS, kRElbowS, kLWristS, kRWristS, kLHand, kRHand, -1, -1};
  for (int i = 0; i < kSmplJoints; ++i)
    if (next[size_t(i)] >= 0) f.bone_end[size_t(i)] = j[size_t(next[size_t(i)])];
  f.bone_end[kHeadS] = {0, 0.97 * H, 0.008 * H};
  // The pelvis bone starts between the hips, so the buttocks follow it.
  return f;
}

// The body's signed distance: each limb blends smoothly into the torso, but
// limbs do not blend into each other (no webbing between the thighs).
double body_sdf(const Frame& f, const V3& p) {
  const double H = f.H, k = 0.018 * H, kt = 0.04 * H;  // limbs into the torso; the torso's own parts
  const auto& j = f.j;
  double torso = ellipsoid(p, {0, 0.935 * H, 0.008 * H}, {0.046 * H, 0.066 * H, 0.056 * H});                  // head
  torso = smin(torso, capsule(p, {0, 0.83 * H, -0.006 * H}, {0, 0.90 * H, 0}, 0.032 * H, 0.032 * H), k);       // neck
  double trunk = ellipsoid(p, {0, 0.755 * H, 0}, {0.10 * H, 0.085 * H, 0.062 * H});                            // chest
  trunk = smin(trunk, ellipsoid(p, {0, 0.65 * H, 0.004 * H}, {0.086 * H, 0.10 * H, 0.058 * H}), kt);           // abdomen
  trunk = smin(trunk, ellipsoid(p, {0, 0.56 * H, -0.004 * H}, {0.095 * H, 0.07 * H, 0.063 * H}), kt);          // pelvis
  torso = smin(torso, trunk, k);
  double body = 1e9;
  for (int side = 0; side < 2; ++side) {
    const int o = side;
    const double sx = side == 0 ? 1 : -1;
    double arm = capsule(p, {sx * 0.045 * H, 0.81 * H, -0.01 * H}, {sx * f.shoulder_x, 0.815 * H, -0.01 * H}, 0.034 * H, 0.034 * H);
    arm = smin(arm, capsule(p, j[kLShoulderS + o], j[kLElbowS + o], 0.031 * H, 0.023 * H), k);
    arm = smin(arm, capsule(p, j[kLElbowS + o], j[kLWristS + o], 0.023 * H, 0.016 * H), k);
    arm = smin(arm, ellipsoid(p, j[kLHand + o], {0.054 * H, 0.013 * H, 0.026 * H}), 0.5 * k);
    double leg = capsule(p, j[kLHipS + o] + V3(0, 0.01 * H, 0), j[kLKneeS + o], 0.056 * H, 0.033 * H);
    leg = smin(leg, capsule(p, j[kLKneeS + o], j[kLAnkleS + o], 0.031 * H, 0.018 * H), k);
    leg = smin(leg, ellipsoid(p, j[kLKneeS + o] + V3(0, -0.07 * H, -0.012 * H), {0.028 * H, 0.065 * H, 0.030 * H}), k);
    leg = smin(leg, capsule(p, {sx * f.hip_x * 0.95, 0.022 * H, f.ankle_z - 0.02 * H},
                            {sx * f.hip_x * 1.05, 0.016 * H, f.ankle_z + f.foot * 0.78 - 0.016 * H}, 0.022 * H, 0.016 * H), 0.5 * k);
    body = std::min({body, smin(torso, arm, k), smin(torso, leg, k)});
  }
  return body;
}

constexpr double kShapeUnit = 1.0;  // per unit β (about one standard deviation of adults)

}  // namespace

std::array<Eigen::Vector3d, kSmplJoints> neutral_rest_joints(double height) { return landmarks(height).j; }

BodyModel generate_neutral_body(const NeutralBodyOptions& o) {
  if (!(o.height > 0.5 && o.height < 2.5)) fail(Where{"", 0, "height"}, "expected a stature between 0.5 and 2.5 m");
  const Frame f = landmarks(o.height);
  const double H = o.height;
  GridSpec grid;
  grid.lo = V3(-0.56 * H, -0.03 * H, -0.15 * H);
  grid.hi = V3(0.56 * H, 1.03 * H, 0.16 * H);
  grid.cell = o.cell;
  TriangleMesh mesh = surface_nets([&](const V3& p) { return body_sdf(f, p); }, grid);
  taubin_smooth(mesh, o.smoothing);
  // Sit the soles on the floor again after smoothing.
  mesh.vertices.col(1).array() -= mesh.vertices.col(1).minCoeff();

  BodyModel b;
  b.source = "strider body generate";
  b.v_template = mesh.vertices;
  b.faces = mesh.faces;
  const int V = b.vertices();

  // Blend weights over the nearest bone's family.
  const double sigma = 0.025 * H / 1.70;
  std::array<std::vector<int>, kSmplJoints> family;
  for (int i = 0; i < kSmplJoints; ++i) {
    family[size_t(i)].push_back(i);
    if (body_layout(BodyFamily::Smpl).parents[size_t(i)] >= 0) family[size_t(i)].push_back(body_layout(BodyFamily::Smpl).parents[size_t(i)]);
    for (int c = 0; c < kSmplJoints; ++c)
      if (body_layout(BodyFamily::Smpl).parents[size_t(c)] == i) family[size_t(i)].push_back(c);
  }
  b.weights = MatrixXdR::Zero(V, kSmplJoints);
  std::vector<int> owner(static_cast<size_t>(V));
  MatrixXdR dist(V, kSmplJoints);
  for (int v = 0; v < V; ++v) {
    V3 p = b.v_template.row(v).transpose();
    for (int i = 0; i < kSmplJoints; ++i) {
      V3 a = f.j[size_t(i)], e = f.bone_end[size_t(i)];
      if (i == kPelvis) a = V3(0, f.hip_y - 0.02 * H, 0);
      dist(v, i) = (p - closest_on_segment(p, a, e)).norm();
    }
    int nearest = 0;
    for (int i = 1; i < kSmplJoints; ++i)
      if (dist(v, i) < dist(v, nearest)) nearest = i;
    owner[size_t(v)] = nearest;
    std::vector<std::pair<double, int>> w;
    for (int i : family[size_t(nearest)]) w.push_back({std::exp(-std::pow((dist(v, i) - dist(v, nearest)) / sigma, 2)), i});
    std::sort(w.begin(), w.end(), [](auto& x, auto& y) { return x.first != y.first ? x.first > y.first : x.second < y.second; });
    if (w.size() > 4) w.resize(4);
    // Tails below half a percent go: they only make far parts follow a joint.
    while (w.size() > 1 && w.back().first < 0.005 * w.front().first) w.pop_back();
    double sum = 0;
    for (auto& [x, i] : w) sum += x;
    for (auto& [x, i] : w) b.weights(v, i) = x / sum;
  }

  // Joint regressor: nearby vertices of the joint's family, Gaussian
  // weights w0, then the least change (Lagrange) that makes Σw = 1 and
  // Σ w·v = the joint exactly.
  b.j_regressor = MatrixXdR::Zero(kSmplJoints, V);
  for (int i = 0; i < kSmplJoints; ++i) {
    std::vector<std::pair<double, int>> near;
    for (int v = 0; v < V; ++v) {
      int own = owner[size_t(v)];
      bool ours = std::find(family[size_t(i)].begin(), family[size_t(i)].end(), own) != family[size_t(i)].end();
      if (ours) near.push_back({(b.v_template.row(v).transpose() - f.j[size_t(i)]).norm(), v});
    }
    std::sort(near.begin(), near.end());
    if (near.size() > 60) near.resize(60);
    if (near.size() < 8) fail(Where{"", 0, "joint regressor"}, std::string("too few vertices near ") + body_layout(BodyFamily::Smpl).names[size_t(i)]);
    const int n = int(near.size());
    double scale = 0;
    for (auto& [d, v] : near) scale += d / n;
    Eigen::VectorXd w0(n);
    Eigen::MatrixXd P(4, n);
    for (int k = 0; k < n; ++k) {
      w0[k] = std::exp(-0.5 * std::pow(near[size_t(k)].first / scale, 2));
      P.col(k) << b.v_template.row(near[size_t(k)].second).transpose(), 1.0;
    }
    w0 /= w0.sum();
    Eigen::Vector4d t;
    t << f.j[size_t(i)], 1.0;
    Eigen::Vector4d lambda = (P * P.transpose()).ldlt().solve(t - P * w0);
    Eigen::VectorXd w = w0 + P.transpose() * lambda;
    for (int k = 0; k < n; ++k) b.j_regressor(i, near[size_t(k)].second) = w[k];
  }

  // Shapes: linear displacement fields per unit β.
  b.shape_names = {"height", "weight", "shoulder_width", "hip_width", "leg_length", "arm_length", "torso_length", "belly"};
  const int B = int(b.shape_names.size());
  b.shapedirs = MatrixXdR::Zero(3 * V, B);
  auto put = [&](int v, int s, const V3& d) {
    for (int c = 0; c < 3; ++c) b.shapedirs(3 * v + c, s) = kShapeUnit * d[c];
  };
  for (int v = 0; v < V; ++v) {
    V3 p = b.v_template.row(v).transpose();
    const double x = p.x(), y = p.y(), z = p.z(), ax = std::abs(x), sx = x >= 0 ? 1 : -1;
    put(v, 0, 0.03 * p);  // 3 % of stature about the floor centre
    V3 out = V3::Zero();
    for (int i = 0; i < kSmplJoints; ++i) {
      double w = b.weights(v, i);
      if (w == 0) continue;
      V3 a = i == kPelvis ? V3(0, f.hip_y - 0.02 * H, 0) : f.j[size_t(i)];
      bool extremity = i == kHeadS || i == kLWristS || i == kRWristS || i == kLHand || i == kRHand || i == kLAnkleS ||
                       i == kRAnkleS || i == kLFoot || i == kRFoot;
      out += w * (extremity ? 0.25 : 1.0) * (p - closest_on_segment(p, a, f.bone_end[size_t(i)]));
    }
    put(v, 1, 0.08 * out);  // girth: 8 % outward from the bones
    put(v, 2, V3(0.012 * H * std::clamp(x / f.shoulder_x, -1.0, 1.0) * smoothstep((y - 0.70 * H) / (0.10 * H)), 0, 0));
    put(v, 3, V3(0.008 * H * std::clamp(x / f.hip_x, -1.0, 1.0) * (1 - smoothstep((y - 0.56 * H) / (0.08 * H))), 0, 0));
    put(v, 4, V3(0, 0.012 * H * std::min(y, f.hip_y) / f.hip_y, 0));
    put(v, 5, V3(sx * 0.012 * H * std::clamp((ax - f.shoulder_x) / (0.44 * H), 0.0, 1.0), 0, 0));
    put(v, 6, V3(0, 0.012 * H * std::clamp((y - f.hip_y) / (f.shoulder_y - f.hip_y), 0.0, 1.0), 0));
    put(v, 7, V3(0, 0, 0.025 * H * std::exp(-std::pow((y - 0.63 * H) / (0.05 * H), 2) - std::pow(x / (0.06 * H), 2)) *
                           smoothstep(z / (0.03 * H))));
  }
  return b;
}

}  // namespace strider
