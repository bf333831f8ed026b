// Deterministic random numbers for rendering: a PCG32 stream per pixel whose
// seed hashes (x, y, frame seed), so results never depend on thread timing.
#pragma once
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>

namespace strider {

inline uint32_t hash_u32(uint32_t x) {  // lowbias32 (Wellons)
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

class Pcg32 {
 public:
  explicit Pcg32(uint64_t seed) : state_(0) {
    next();
    state_ += seed;
    next();
  }
  uint32_t next() {
    uint64_t old = state_;
    state_ = old * 6364136223846793005ULL + 1442695040888963407ULL;
    uint32_t xorshifted = uint32_t(((old >> 18u) ^ old) >> 27u);
    uint32_t rot = uint32_t(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32 - rot) & 31));
  }
  float uniform() { return float(next() >> 8) * (1.0f / 16777216.0f); }  // [0, 1)

 private:
  uint64_t state_;
};

// An orthonormal basis around unit n (Duff et al. 2017).
inline void basis(const glm::vec3& n, glm::vec3& t, glm::vec3& b) {
  float sign = std::copysign(1.0f, n.z);
  float a = -1.0f / (sign + n.z);
  float bb = n.x * n.y * a;
  t = glm::vec3(1.0f + sign * n.x * n.x * a, sign * bb, -sign * n.x);
  b = glm::vec3(bb, sign + n.y * n.y * a, -n.y);
}

inline glm::vec3 cosine_hemisphere(const glm::vec3& n, float u1, float u2) {
  float r = std::sqrt(u1), phi = 6.2831853f * u2;
  glm::vec3 t, b;
  basis(n, t, b);
  return glm::normalize(r * std::cos(phi) * t + r * std::sin(phi) * b + std::sqrt(std::max(0.0f, 1 - u1)) * n);
}

// Uniform direction within a cone of half-angle with cosine cos_max around axis.
inline glm::vec3 sample_cone(const glm::vec3& axis, float cos_max, float u1, float u2) {
  float cos_t = 1.0f - u1 * (1.0f - cos_max);
  float sin_t = std::sqrt(std::max(0.0f, 1 - cos_t * cos_t));
  float phi = 6.2831853f * u2;
  glm::vec3 t, b;
  basis(axis, t, b);
  return glm::normalize(sin_t * std::cos(phi) * t + sin_t * std::sin(phi) * b + cos_t * axis);
}

}  // namespace strider
