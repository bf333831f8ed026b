#include "core/math.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace strider {

Quat axis_rotation(char axis, double radians) {
  Vec3 a(0.0);
  switch (axis) {
    case 'x': case 'X': a.x = 1; break;
    case 'y': case 'Y': a.y = 1; break;
    case 'z': case 'Z': a.z = 1; break;
    default: fail(std::string("unknown rotation axis '") + axis + "'");
  }
  return glm::angleAxis(radians, a);
}

Quat euler_to_quat(std::string_view order, const Vec3& r) {
  Quat q(1, 0, 0, 0);
  for (size_t i = 0; i < order.size(); ++i) q = q * axis_rotation(order[i], r[int(i)]);
  return q;
}

namespace {
int axis_index(char c) { return (c | 32) - 'x'; }
}  // namespace

// Decomposes R = R_i(a)·R_j(b)·R_k(c) for distinct axes i, j, k (Tait–Bryan).
Vec3 quat_to_euler(std::string_view order, const Quat& q) {
  if (order.size() != 3) fail("euler order must name three axes, got '" + std::string(order) + "'");
  int i = axis_index(order[0]), j = axis_index(order[1]), k = axis_index(order[2]);
  Mat3 m = glm::mat3_cast(glm::normalize(q));  // m[col][row]
  auto M = [&](int r, int c) { return m[c][r]; };
  // Parity: +1 for cyclic orders (XYZ, YZX, ZXY), -1 otherwise.
  double s = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
  double sb = s * M(i, k);
  sb = std::clamp(sb, -1.0, 1.0);
  double b = std::asin(sb);
  double a, c;
  if (std::abs(sb) < 0.9999999) {
    a = std::atan2(-s * M(j, k), M(k, k));
    c = std::atan2(-s * M(i, j), M(i, i));
  } else {  // gimbal lock: put everything into a
    a = std::atan2(s * M(k, j), M(j, j));
    c = 0;
  }
  return {a, b, c};
}

double wrap_angle(double a) {
  a = std::fmod(a + kPi, 2 * kPi);
  if (a <= 0) a += 2 * kPi;
  return a - kPi;
}

Quat rotation_between(const Vec3& from, const Vec3& to) {
  double d = glm::dot(from, to);
  if (d > 1 - 1e-12) return Quat(1, 0, 0, 0);
  if (d < -1 + 1e-12) {
    Vec3 axis = glm::cross(Vec3(1, 0, 0), from);
    if (glm::length(axis) < 1e-6) axis = glm::cross(Vec3(0, 1, 0), from);
    return glm::angleAxis(kPi, glm::normalize(axis));
  }
  Vec3 c = glm::cross(from, to);
  Quat q(1 + d, c.x, c.y, c.z);
  return glm::normalize(q);
}

}  // namespace strider
