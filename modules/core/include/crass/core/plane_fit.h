#pragma once

#include <Eigen/Core>

namespace crass {

/// A best-fit plane from principal component analysis.
struct Plane {
  /// Mean of the points; lies on the plane.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  /// Right-handed orthonormal frame: columns are the first in-plane axis (largest
  /// variance), the second in-plane axis, and the unit normal (smallest variance).
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  /// Variances along the three columns of `axes` (descending).
  Eigen::Vector3d variances = Eigen::Vector3d::Zero();

  Eigen::Vector3d
  normal() const
  {
    return axes.col(2);
  }
};

/// Fits a plane to `points` (3 x n, n >= 1) by PCA of their covariance.
/// With fewer than three points, or collinear points, the normal is still a unit
/// vector orthogonal to the principal direction, but not unique.
Plane
fitPlane(const Eigen::Ref<const Eigen::Matrix3Xd>& points);

/// Same, from an accumulated centroid and (population) covariance matrix. This is the
/// form the per-point filters use, so no point list is stored.
Plane
fitPlane(const Eigen::Vector3d& centroid, const Eigen::Matrix3d& covariance);

} // namespace crass
