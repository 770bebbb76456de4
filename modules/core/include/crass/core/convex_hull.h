#pragma once

#include <Eigen/Core>

#include <vector>

namespace crass {

/// Convex hull of 2D points (2 x n) by Andrew's monotone chain. Returns the column
/// indices of the hull vertices in counter-clockwise order, without collinear
/// points and without repeating the first vertex. Fewer than three distinct
/// points give the distinct points themselves (at most two).
std::vector<int>
convexHull2d(const Eigen::Ref<const Eigen::Matrix2Xd>& points);

} // namespace crass
