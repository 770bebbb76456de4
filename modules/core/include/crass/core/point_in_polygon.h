#pragma once

#include <Eigen/Core>

namespace crass {

/// True when `p` lies inside the simple polygon whose vertices are the columns of
/// `polygon` (2 x n, either orientation, first vertex not repeated) or on its
/// border (within `tolerance`, in the polygon's units). Crossing-number rule.
bool
pointInPolygon(const Eigen::Ref<const Eigen::Matrix2Xd>& polygon, const Eigen::Vector2d& p, double tolerance = 1e-12);

} // namespace crass
