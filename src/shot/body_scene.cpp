#include "shot/body_scene.h"

namespace strider {

Mesh body_mesh(const BodyModel& body, const PosedBody& posed, Colour colour) {
  Mesh m;
  m.colour = colour;
  const Eigen::Index n = posed.vertices.rows();
  m.positions.resize(size_t(n));
  m.normals.resize(size_t(n));
  for (Eigen::Index v = 0; v < n; ++v) {
    m.positions[size_t(v)] = glm::vec3(float(posed.vertices(v, 0)), float(posed.vertices(v, 1)), float(posed.vertices(v, 2)));
    m.normals[size_t(v)] = glm::vec3(float(posed.normals(v, 0)), float(posed.normals(v, 1)), float(posed.normals(v, 2)));
  }
  m.triangles.resize(size_t(body.faces.rows()));
  for (Eigen::Index f = 0; f < body.faces.rows(); ++f)
    m.triangles[size_t(f)] = glm::uvec3(unsigned(body.faces(f, 0)), unsigned(body.faces(f, 1)), unsigned(body.faces(f, 2)));
  return m;
}

}  // namespace strider
