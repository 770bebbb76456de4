#pragma once

// A triangulated sheet with a square hole: the small mesh the mesh-assessment tests
// place new points on. Shared by the assess and tools suites.

#include <crass/assess/assessment_mesh.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <vector>

namespace crass::test {

/// A point at (x, y, z) with the normal +z.
inline pcl::PointNormal
pointAt(double x, double y, double z)
{
  pcl::PointNormal p;
  p.getVector3fMap() = Eigen::Vector3f(float(x), float(y), float(z));
  p.getNormalVector3fMap() = Eigen::Vector3f(0, 0, 1);
  return p;
}

/// An n x n vertex grid at spacing 1 in z = 0, triangulated, without the triangles
/// touching the vertices inside the square hole [lo, hi]^2 (so the hole's rim runs
/// around the square (lo-1, hi+1)), and with those vertices dropped; lo = n: no hole.
struct GridMesh {
  pcl::PointCloud<pcl::PointNormal> vertices;
  std::vector<MeshTriangle> triangles;
  std::vector<std::int32_t> grid; // the cell -> vertex map, -1 in the hole
};

inline GridMesh
gridWithHole(int n, int lo, int hi)
{
  GridMesh m;
  m.grid.assign(std::size_t(n * n), -1);
  const auto inHole = [&](int i, int j) { return i >= lo && i <= hi && j >= lo && j <= hi; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      if (!inHole(i, j)) {
        m.grid[std::size_t(j * n + i)] = std::int32_t(m.vertices.size());
        m.vertices.push_back(pointAt(i, j, 0));
      }
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const std::int32_t a = m.grid[std::size_t(j * n + i)], b = m.grid[std::size_t(j * n + i + 1)],
                         c = m.grid[std::size_t((j + 1) * n + i)], d = m.grid[std::size_t((j + 1) * n + i + 1)];
      if (a < 0 || b < 0 || c < 0 || d < 0)
        continue;
      m.triangles.push_back({std::uint32_t(a), std::uint32_t(b), std::uint32_t(d)});
      m.triangles.push_back({std::uint32_t(a), std::uint32_t(d), std::uint32_t(c)});
    }
  return m;
}

} // namespace crass::test
