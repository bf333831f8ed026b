#include "body/surface_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <map>
#include <unordered_map>
#include <vector>

#include "core/check.h"
#include "core/error.h"
#include "core/parallel.h"

namespace strider {

TriangleMesh surface_nets(const std::function<double(const Eigen::Vector3d&)>& sdf, const GridSpec& g) {
  const int nx = int(std::ceil((g.hi.x() - g.lo.x()) / g.cell)) + 1, ny = int(std::ceil((g.hi.y() - g.lo.y()) / g.cell)) + 1,
            nz = int(std::ceil((g.hi.z() - g.lo.z()) / g.cell)) + 1;
  auto at = [&](int i, int j, int k) { return (size_t(k) * size_t(ny) + size_t(j)) * size_t(nx) + size_t(i); };
  auto point = [&](int i, int j, int k) { return Eigen::Vector3d(g.lo.x() + i * g.cell, g.lo.y() + j * g.cell, g.lo.z() + k * g.cell); };
  std::vector<double> s(size_t(nx) * ny * nz);
  parallel_for(nz, 1, [&](long k0, long) {
    const int k = int(k0);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        double v = sdf(point(i, j, k));
        s[at(i, j, k)] = v == 0 ? 1e-12 : v;  // no sample exactly on the surface
      }
  });
  for (int k = 0; k < nz; k += nz - 1)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        STRIDER_CHECK(s[at(i, j, k)] >= 0, "the body stays inside its grid");

  // One vertex per crossed cell.
  std::vector<int> vid(size_t(nx) * ny * nz, -1);
  std::vector<Eigen::Vector3d> verts;
  static const int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  static const int edge[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3}, {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  for (int k = 0; k + 1 < nz; ++k)
    for (int j = 0; j + 1 < ny; ++j)
      for (int i = 0; i + 1 < nx; ++i) {
        double v[8];
        int inside = 0;
        for (int c = 0; c < 8; ++c) {
          v[c] = s[at(i + corner[c][0], j + corner[c][1], k + corner[c][2])];
          inside += v[c] < 0;
        }
        if (inside == 0 || inside == 8) continue;
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        int crossings = 0;
        for (auto& e : edge) {
          double a = v[e[0]], b = v[e[1]];
          if ((a < 0) == (b < 0)) continue;
          double t = a / (a - b);
          Eigen::Vector3d pa = point(i + corner[e[0]][0], j + corner[e[0]][1], k + corner[e[0]][2]);
          Eigen::Vector3d pb = point(i + corner[e[1]][0], j + corner[e[1]][1], k + corner[e[1]][2]);
          sum += pa + t * (pb - pa);
          ++crossings;
        }
        vid[at(i, j, k)] = int(verts.size());
        verts.push_back(sum / crossings);
      }

  // One quad per crossed grid edge, from the four cells around it.
  std::vector<std::array<int, 3>> tris;
  auto quad = [&](int a, int b, int c, int d, bool flip) {
    if (a < 0 || b < 0 || c < 0 || d < 0) return;
    if (flip) std::swap(b, d);
    // Split along the shorter diagonal.
    if ((verts[size_t(a)] - verts[size_t(c)]).squaredNorm() <= (verts[size_t(b)] - verts[size_t(d)]).squaredNorm()) {
      tris.push_back({a, b, c});
      tris.push_back({a, c, d});
    } else {
      tris.push_back({a, b, d});
      tris.push_back({b, c, d});
    }
  };
  for (int k = 1; k + 1 < nz; ++k)
    for (int j = 1; j + 1 < ny; ++j)
      for (int i = 1; i + 1 < nx; ++i) {
        const double here = s[at(i, j, k)];
        const bool in = here < 0;
        if ((s[at(i + 1, j, k)] < 0) != in)
          quad(vid[at(i, j - 1, k - 1)], vid[at(i, j, k - 1)], vid[at(i, j, k)], vid[at(i, j - 1, k)], in);
        if ((s[at(i, j + 1, k)] < 0) != in)
          quad(vid[at(i - 1, j, k - 1)], vid[at(i - 1, j, k)], vid[at(i, j, k)], vid[at(i, j, k - 1)], in);
        if ((s[at(i, j, k + 1)] < 0) != in)
          quad(vid[at(i - 1, j - 1, k)], vid[at(i, j - 1, k)], vid[at(i, j, k)], vid[at(i - 1, j, k)], in);
      }
  TriangleMesh m;
  m.vertices.resize(Eigen::Index(verts.size()), 3);
  for (size_t v = 0; v < verts.size(); ++v) m.vertices.row(Eigen::Index(v)) = verts[v].transpose();
  m.faces.resize(Eigen::Index(tris.size()), 3);
  for (size_t t = 0; t < tris.size(); ++t)
    for (int c = 0; c < 3; ++c) m.faces(Eigen::Index(t), c) = tris[t][size_t(c)];
  if (signed_volume(m) < 0) m.faces.col(1).swap(m.faces.col(2));  // outward
  return m;
}

void taubin_smooth(TriangleMesh& m, int iterations, double lambda, double mu) {
  const Eigen::Index n = m.vertices.rows();
  std::vector<std::vector<int>> nb(static_cast<size_t>(n));
  for (Eigen::Index f = 0; f < m.faces.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      int a = m.faces(f, c), b = m.faces(f, (c + 1) % 3);
      nb[size_t(a)].push_back(b);
      nb[size_t(b)].push_back(a);
    }
  for (auto& v : nb) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }
  MatrixXdR next(n, 3);
  for (int it = 0; it < 2 * iterations; ++it) {
    const double f = it % 2 ? mu : lambda;
    for (Eigen::Index v = 0; v < n; ++v) {
      Eigen::RowVector3d mean = Eigen::RowVector3d::Zero();
      for (int u : nb[size_t(v)]) mean += m.vertices.row(u);
      if (!nb[size_t(v)].empty()) mean /= double(nb[size_t(v)].size());
      next.row(v) = m.vertices.row(v) + f * (nb[size_t(v)].empty() ? Eigen::RowVector3d::Zero() : Eigen::RowVector3d(mean - m.vertices.row(v)));
    }
    m.vertices.swap(next);
  }
}

bool is_watertight(const TriangleMesh& m) {
  std::map<std::pair<int, int>, int> directed;
  for (Eigen::Index f = 0; f < m.faces.rows(); ++f)
    for (int c = 0; c < 3; ++c) {
      int a = m.faces(f, c), b = m.faces(f, (c + 1) % 3);
      if (a == b) return false;
      if (++directed[{a, b}] > 1) return false;
    }
  for (auto& [e, count] : directed)
    if (!directed.count({e.second, e.first})) return false;
  return true;
}

double signed_volume(const TriangleMesh& m) {
  double v = 0;
  for (Eigen::Index f = 0; f < m.faces.rows(); ++f) {
    Eigen::Vector3d a = m.vertices.row(m.faces(f, 0)), b = m.vertices.row(m.faces(f, 1)), c = m.vertices.row(m.faces(f, 2));
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

}  // namespace strider
