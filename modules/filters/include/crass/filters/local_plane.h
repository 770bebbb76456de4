#pragma once

#include <crass/core/plane_fit.h>
#include <crass/filters/point_access.h>

#include <pcl/point_cloud.h>
#include <pcl/types.h>

#include <Eigen/Core>

#include <cstddef>

namespace crass {

/// First and second moments of a point's neighbourhood, as offsets from the point:
/// moments relative to the point keep the covariance accurate far from the origin.
struct LocalMoments {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  /// Points counted, the point itself (at offset zero) included.
  std::size_t used = 1;

  /// The least-squares plane through them (paper Sec. 3.5's local plane, the PCA of
  /// normal estimation), its centroid as an offset from the point.
  Plane
  plane() const
  {
    const Eigen::Vector3d mean = sum / double(used);
    return fitPlane(mean, outer / double(used) - mean * mean.transpose());
  }
};

/// The moments of `self` and its `count` neighbours (entries equal to `self` are
/// skipped, so a search result that lists the point itself can be passed as it is).
template <typename PointT>
LocalMoments
localMoments(const pcl::PointCloud<PointT>& cloud, pcl::index_t self, const pcl::index_t* neighbours, std::size_t count)
{
  LocalMoments m;
  const Eigen::Vector3d p = positionOf(cloud[ix(self)]);
  for (std::size_t k = 0; k < count; ++k) {
    if (neighbours[k] == self)
      continue;
    const Eigen::Vector3d d = positionOf(cloud[ix(neighbours[k])]) - p;
    m.sum += d;
    m.outer += d * d.transpose();
    ++m.used;
  }
  return m;
}

} // namespace crass
