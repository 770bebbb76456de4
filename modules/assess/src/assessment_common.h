#pragma once

// Internal: the footprint test shared by assessFill and assessMeshFill.

#include <crass/core/plane_fit.h>
#include <crass/filters/point_access.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/search.h>

#include <Eigen/Core>

#include <cmath>
#include <limits>

namespace crass::detail {

/// Where a new point lies relative to the scanned surface `cloud`.
struct FootprintTest {
  /// Distance to the nearest point of `cloud` (AMD).
  double nearest = std::numeric_limits<double>::infinity();
  /// Farther than the rim distance, and displaced more along the PCA plane of the
  /// `k` nearest points than along its normal: past the scan's edge, not above it.
  bool past_rim = false;
};

/// The footprint test of `p` against `cloud` (searched by `search`), lengths in AMD.
inline FootprintTest
footprintTest(const pcl::PointCloud<pcl::PointNormal>& cloud,
              const pcl::search::Search<pcl::PointNormal>& search,
              const Eigen::Vector3d& p,
              int k,
              double amd,
              double rim_distance)
{
  FootprintTest t;
  pcl::PointNormal q;
  q.getVector3fMap() = p.cast<float>();
  pcl::Indices nn;
  std::vector<float> d2;
  if (search.nearestKSearch(q, k, nn, d2) <= 0)
    return t;
  t.nearest = std::sqrt(double(d2[0])) / amd;
  if (!(t.nearest > rim_distance) || nn.size() < 3)
    return t;
  Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(nn.size()));
  for (std::size_t j = 0; j < nn.size(); ++j)
    m.col(static_cast<Eigen::Index>(j)) = positionOf(cloud[static_cast<std::size_t>(nn[j])]);
  const Eigen::Vector3d n = fitPlane(m).normal();
  const Eigen::Vector3d offset = p - positionOf(cloud[static_cast<std::size_t>(nn[0])]);
  const double along = std::abs(offset.dot(n));
  t.past_rim = (offset - offset.dot(n) * n).norm() > along;
  return t;
}

} // namespace crass::detail
