// What the renderer draws, as plain geometry: it knows nothing about motion.
// shot/ turns joints, bones, contacts and trajectories into these.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace strider {

using Colour = glm::vec3;  // linear RGB albedo in [0, 1]

// `id` on every primitive: which object it belongs to, for the body-id AOV
// (0 is the background: ground, paths; a shot numbers its subjects 1, 2, ...).
struct Sphere {
  glm::vec3 centre;
  float radius;
  Colour colour;
  uint32_t id = 0;
};

// A bone: a round linear curve from a to b (Embree closes it with spheres).
struct Capsule {
  glm::vec3 a, b;
  float radius;
  Colour colour;
  uint32_t id = 0;
};

// A connected curve (e.g. a trajectory on the ground).
struct Polyline {
  std::vector<glm::vec3> points;
  float radius;
  Colour colour;
  uint32_t id = 0;
};

// A triangle mesh (a skinned body): per-vertex normals give smooth shading.
struct Mesh {
  std::vector<glm::vec3> positions, normals;  // normals: unit, one per position
  std::vector<glm::uvec3> triangles;
  Colour colour{0.8f, 0.8f, 0.8f};
  uint32_t id = 0;
};

struct Ground {
  float half_size = 100;  // metres; the plane is y = 0
  float checker = 0.5f;   // checker square size, metres
  Colour a{0.62f, 0.62f, 0.60f}, b{0.48f, 0.48f, 0.47f};
};

struct SceneDesc {
  std::vector<Sphere> spheres;
  std::vector<Capsule> capsules;
  std::vector<Polyline> curves;
  // Curves that stay for a whole shot (a requested path): built once, kept
  // by EmbreeScene::update, so a frame only rebuilds what moves.
  std::vector<Polyline> fixed_curves;
  std::vector<Mesh> meshes;
  Ground ground;
};

}  // namespace strider
