#include "crass_quality_oracle.h"
#include "crass_quality_spacer.h"

#include <crass/filters/amd_estimation.h>
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>

namespace crass::quality {

double
estimateAmdOf(const pcl::PointCloud<pcl::PointNormal>& cloud)
{
  const auto shared = cloud.makeShared();
  const pcl::Indices all = finiteIndices(cloud);
  return estimateAmd(cloud, all, *makeSearch<pcl::PointNormal>(shared, all));
}

namespace {

/// Darts on triangle `t`, each kept when `spacer` finds it clear of the points kept
/// before, with the triangle's unit normal (turned to agree with the vertex normals)
/// or, when `smooth` and every vertex has one, the vertex normals interpolated.
void
dartsOn(const pcl::PointCloud<pcl::PointNormal>& vertices,
        const MeshTriangle& t,
        double spacing,
        bool smooth,
        std::mt19937_64& rng,
        Spacer& spacer,
        pcl::PointCloud<pcl::PointNormal>& out)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::Vector3d a = positionOf(vertices[t[0]]), b = positionOf(vertices[t[1]]), c = positionOf(vertices[t[2]]);
  Eigen::Vector3d n = (b - a).cross(c - a);
  const double area2 = n.norm();
  if (!(area2 > 0.0))
    return;
  n /= area2;
  Eigen::Vector3d vertex_normals = Eigen::Vector3d::Zero();
  bool all = true;
  for (std::uint32_t v : t) {
    all = all && hasUsableNormal(vertices[v]);
    if (hasUsableNormal(vertices[v]))
      vertex_normals += normalOf(vertices[v]);
  }
  if (n.dot(vertex_normals) < 0.0)
    n = -n;
  // Darts at sixteen per spacing^2 of area, nearly a maximal Poisson-disk sampling
  // (the count rounded at random, so that small triangles get their share), each
  // kept when clear of those before.
  const double expected = 16.0 * 0.5 * area2 / (spacing * spacing);
  const auto darts = static_cast<int>(expected + unit(rng));
  for (int k = 0; k < darts; ++k) {
    double u = unit(rng), v = unit(rng);
    if (u + v > 1.0) {
      u = 1.0 - u;
      v = 1.0 - v;
    }
    const Eigen::Vector3d p = a + u * (b - a) + v * (c - a);
    if (!spacer.clear(p))
      continue;
    spacer.insert(p);
    Eigen::Vector3d normal = n;
    if (smooth && all) {
      const Eigen::Vector3d blend = (1.0 - u - v) * normalOf(vertices[t[0]]).normalized() +
                                    u * normalOf(vertices[t[1]]).normalized() +
                                    v * normalOf(vertices[t[2]]).normalized();
      if (blend.norm() > 1e-6)
        normal = blend.normalized();
    }
    pcl::PointNormal q;
    q.getVector3fMap() = p.cast<float>();
    q.getNormalVector3fMap() = normal.cast<float>();
    q.curvature = 0.0f;
    out.push_back(q);
  }
}

bool
validTriangle(const pcl::PointCloud<pcl::PointNormal>& vertices, const MeshTriangle& t)
{
  return t[0] < vertices.size() && t[1] < vertices.size() && t[2] < vertices.size();
}

} // namespace

pcl::PointCloud<pcl::PointNormal>
sampleMeshNear(const pcl::PointCloud<pcl::PointNormal>& vertices,
               const std::vector<MeshTriangle>& triangles,
               const std::vector<ArtificialCavity>& cavities,
               double spacing,
               double margin,
               std::uint64_t seed,
               bool smooth)
{
  pcl::PointCloud<pcl::PointNormal> out;
  if (!(spacing > 0.0))
    return out;
  std::mt19937_64 rng(seed);
  Spacer spacer(spacing);
  for (const MeshTriangle& t : triangles) {
    if (!validTriangle(vertices, t))
      continue;
    const Eigen::Vector3d a = positionOf(vertices[t[0]]), b = positionOf(vertices[t[1]]),
                          c = positionOf(vertices[t[2]]);
    const Eigen::Vector3d centroid = (a + b + c) / 3.0;
    const double size = std::max({(a - centroid).norm(), (b - centroid).norm(), (c - centroid).norm()});
    const bool near = std::any_of(cavities.begin(), cavities.end(), [&](const ArtificialCavity& cavity) {
      return (centroid - cavity.centre).norm() <= cavity.reach() + margin + size;
    });
    if (near)
      dartsOn(vertices, t, spacing, smooth, rng, spacer, out);
  }
  return out;
}

pcl::PointCloud<pcl::PointNormal>
sampleMesh(const pcl::PointCloud<pcl::PointNormal>& vertices,
           const std::vector<MeshTriangle>& triangles,
           std::size_t count,
           std::uint64_t seed)
{
  double area = 0.0;
  for (const MeshTriangle& t : triangles)
    if (validTriangle(vertices, t))
      area += 0.5 * (positionOf(vertices[t[1]]) - positionOf(vertices[t[0]]))
                        .cross(positionOf(vertices[t[2]]) - positionOf(vertices[t[0]]))
                        .norm();
  pcl::PointCloud<pcl::PointNormal> out;
  if (!(area > 0.0) || count == 0)
    return out;
  // A first draw at the spacing of a square grid of `count` points, a second at the
  // spacing corrected by the count it gave.
  double spacing = std::sqrt(area / double(count));
  for (int pass = 0; pass < 2; ++pass) {
    out.clear();
    std::mt19937_64 rng(seed);
    Spacer spacer(spacing);
    for (const MeshTriangle& t : triangles)
      if (validTriangle(vertices, t))
        dartsOn(vertices, t, spacing, true, rng, spacer, out);
    if (out.empty())
      break;
    spacing *= std::sqrt(double(out.size()) / double(count));
  }
  return out;
}

pcl::PointCloud<pcl::PointNormal>
sampleMeshLike(const pcl::PointCloud<pcl::PointNormal>& vertices,
               const std::vector<MeshTriangle>& triangles,
               const std::vector<ArtificialCavity>& cavities,
               double amd,
               std::uint64_t seed,
               bool smooth)
{
  const double margin = 10.0 * amd;
  pcl::PointCloud<pcl::PointNormal> first = sampleMeshNear(vertices, triangles, cavities, amd, margin, seed, smooth);
  if (first.size() < 2)
    return first;
  const double measured = estimateAmdOf(first);
  if (!(measured > 0.0))
    return first;
  return sampleMeshNear(vertices, triangles, cavities, amd * amd / measured, margin, seed, smooth);
}

pcl::PointCloud<pcl::PointNormal>
turnedAbout(const pcl::PointCloud<pcl::PointNormal>& cloud,
            const Eigen::Vector3d& point,
            const Eigen::Vector3d& axis,
            double angle,
            double shift)
{
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  pcl::PointCloud<pcl::PointNormal> out = cloud;
  for (pcl::PointNormal& q : out) {
    const Eigen::Vector3d p = point + turn * (positionOf(q) - point) + shift * axis.normalized();
    q.getVector3fMap() = p.cast<float>();
    q.getNormalVector3fMap() = (turn * normalOf(q)).cast<float>();
  }
  return out;
}

} // namespace crass::quality
