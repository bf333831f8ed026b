// A closed triangle mesh from a signed distance function (negative inside):
// Surface Nets (Gibson 1998) on a regular grid, one vertex per cell the
// surface crosses (the mean of its edge crossings), one quad per grid edge
// the surface crosses (split into two triangles), oriented outward; then
// Taubin smoothing (λ|μ, no shrinking). On a field that is closed inside the
// grid and thicker than a cell everywhere, the mesh is watertight.
#pragma once
#include <Eigen/Core>
#include <functional>

#include "body/body_model.h"

namespace strider {

struct TriangleMesh {
  MatrixXdR vertices;                                          // (V, 3)
  Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor> faces;  // (F, 3)
};

struct GridSpec {
  Eigen::Vector3d lo, hi;  // box; the field must be positive on its boundary
  double cell = 0.015;     // m
};

TriangleMesh surface_nets(const std::function<double(const Eigen::Vector3d&)>& sdf, const GridSpec& grid);

// Taubin λ|μ smoothing over the mesh's vertex neighbourhoods.
void taubin_smooth(TriangleMesh& mesh, int iterations, double lambda = 0.5, double mu = -0.53);

// Every undirected edge in exactly two faces, once in each direction.
bool is_watertight(const TriangleMesh& mesh);
double signed_volume(const TriangleMesh& mesh);

}  // namespace strider
