// Geometry types (GLM, double precision for motion so round trips stay far
// below 1e-5 m) and the handful of rotation helpers every stage shares.
// Conventions (DESIGN.md): metres, Y up, right-handed, characters face +Z.
#pragma once
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <string_view>

namespace strider {

using Vec3 = glm::dvec3;
using Quat = glm::dquat;
using Mat3 = glm::dmat3;

constexpr double kPi = 3.14159265358979323846;
// Metrics and costs are reported in centimetres of the metres strider works in.
constexpr double kCm = 100.0;
inline double deg_to_rad(double d) { return d * kPi / 180.0; }
inline double rad_to_deg(double r) { return r * 180.0 / kPi; }
// Smooth 0→1 ramp with zero slope at both ends, t clamped to [0, 1].
inline double smoothstep(double t) {
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  return t * t * (3 - 2 * t);
}

// Rotation about one axis ('x', 'y' or 'z'), angle in radians.
Quat axis_rotation(char axis, double radians);

// Euler angles applied in the order the axes are listed (intrinsic, the BVH
// and ASF convention): order "ZYX" with angles (a,b,c) is Rz(a)·Ry(b)·Rx(c).
Quat euler_to_quat(std::string_view order, const Vec3& radians);
// Inverse of euler_to_quat for any of the six orders (radians).
Vec3 quat_to_euler(std::string_view order, const Quat& q);

// Rotation about +Y by `yaw` radians; yaw 0 faces +Z, positive turns toward +X (left).
inline Quat yaw_rotation(double yaw) { return axis_rotation('y', yaw); }
// Heading angle of a horizontal direction: atan2(x, z).
inline double heading_of(const Vec3& dir) { return std::atan2(dir.x, dir.z); }
// Wraps an angle into (-pi, pi].
double wrap_angle(double a);

// Shortest rotation taking unit vector `from` onto unit vector `to`.
Quat rotation_between(const Vec3& from, const Vec3& to);

}  // namespace strider
