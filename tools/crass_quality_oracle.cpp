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

pcl::PointCloud<pcl::PointNormal>
sampleMeshNear(const pcl::PointCloud<pcl::PointNormal>& vertices,
               const std::vector<MeshTriangle>& triangles,
               const std::vector<ArtificialCavity>& cavities,
               double spacing,
               double margin,
               std::uint64_t seed)
{
  pcl::PointCloud<pcl::PointNormal> out;
  if (!(spacing > 0.0))
    return out;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Spacer spacer(spacing);
  for (const MeshTriangle& t : triangles) {
    if (t[0] >= vertices.size() || t[1] >= vertices.size() || t[2] >= vertices.size())
      continue;
    const Eigen::Vector3d a = positionOf(vertices[t[0]]), b = positionOf(vertices[t[1]]),
                          c = positionOf(vertices[t[2]]);
    const Eigen::Vector3d centroid = (a + b + c) / 3.0;
    const double size = std::max({(a - centroid).norm(), (b - centroid).norm(), (c - centroid).norm()});
    const bool near = std::any_of(cavities.begin(), cavities.end(), [&](const ArtificialCavity& cavity) {
      return (centroid - cavity.centre).norm() <= cavity.reach() + margin + size;
    });
    if (!near)
      continue;
    Eigen::Vector3d n = (b - a).cross(c - a);
    const double area2 = n.norm();
    if (!(area2 > 0.0))
      continue;
    n /= area2;
    Eigen::Vector3d vertex_normals = Eigen::Vector3d::Zero();
    for (std::uint32_t v : t)
      if (hasUsableNormal(vertices[v]))
        vertex_normals += normalOf(vertices[v]);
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
      pcl::PointNormal q;
      q.getVector3fMap() = p.cast<float>();
      q.getNormalVector3fMap() = n.cast<float>();
      q.curvature = 0.0f;
      out.push_back(q);
    }
  }
  return out;
}

pcl::PointCloud<pcl::PointNormal>
sampleMeshLike(const pcl::PointCloud<pcl::PointNormal>& vertices,
               const std::vector<MeshTriangle>& triangles,
               const std::vector<ArtificialCavity>& cavities,
               double amd,
               std::uint64_t seed)
{
  const double margin = 10.0 * amd;
  pcl::PointCloud<pcl::PointNormal> first = sampleMeshNear(vertices, triangles, cavities, amd, margin, seed);
  if (first.size() < 2)
    return first;
  const double measured = estimateAmdOf(first);
  if (!(measured > 0.0))
    return first;
  return sampleMeshNear(vertices, triangles, cavities, amd * amd / measured, margin, seed);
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
