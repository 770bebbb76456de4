#pragma once

#include <Eigen/Core>

#include <limits>
#include <vector>

namespace crass {

/// The largest angular gap around an apex and where it opens.
struct TangentGap {
  /// Width of the largest gap between consecutive neighbour directions, including
  /// the wrap-around gap, radians in (0, 2 pi]; 2 pi with fewer than two directions.
  double angle = 2.0 * EIGEN_PI;
  /// Unit direction of the gap's bisector in the plane: the direction "into the
  /// void" of a rim point. Zero when there are no directions at all.
  Eigen::Vector2d bisector = Eigen::Vector2d::Zero();
};

/// A right-handed orthonormal basis (columns x, y) of the plane orthogonal to the
/// unit `normal`, so that x, y, normal is right-handed.
Eigen::Matrix<double, 3, 2>
tangentBasis(const Eigen::Vector3d& normal);

/// The largest angular gap of the in-plane neighbour offsets (2 x n, apex at the
/// origin) and its bisector. Zero offsets carry no direction and are ignored. Angles
/// are accurate to 2e-5 rad (a polynomial, not std::atan2: this runs for every point).
/// `scratch` is reused between calls to avoid allocations.
TangentGap
largestTangentGap(const Eigen::Ref<const Eigen::Matrix2Xd>& offsets, std::vector<double>& scratch);

/// Radius of the largest circle through the apex (the origin), centred on the ray
/// along the unit `direction`, with no offset strictly inside (2 x n). A neighbour q
/// with q . d > 0 bounds it at |q|^2 / (2 q . d); with none in front of the apex the
/// circle is unbounded and `limit` is returned. Same unit as the offsets.
double
emptyCircleRadius(const Eigen::Ref<const Eigen::Matrix2Xd>& offsets,
                  const Eigen::Vector2d& direction,
                  double limit = std::numeric_limits<double>::infinity());

} // namespace crass
