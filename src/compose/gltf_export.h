// glTF 2.0 binary (.glb) export of a body fitted to a motion (tinygltf):
// one skinned mesh (the shaped rest pose, normals, 4 joints and weights per
// vertex), its 24-joint skeleton as nodes with an inverse-bind matrix each,
// and one animation (a rotation per joint and the root's translation per
// frame, LINEAR). Y up, metres, +Z forward: glTF's own conventions and
// strider's, so Blender and three.js open it as is.
#pragma once
#include <filesystem>
#include <string>

#include "body/fit.h"

namespace strider {

struct GltfExportInfo {
  int vertices = 0, triangles = 0, joints = 0, frames = 0;
  double seconds = 0;
};

// Writes atomically. `name` labels the scene, mesh and animation.
GltfExportInfo write_body_glb(const std::filesystem::path& path, const BodyModel& body, const BodyFit& fit, double fps,
                              const std::string& name);

}  // namespace strider
