#pragma once

#include <Eigen/Core>

namespace crass {

/// Distance from `p` to the triangle (a, b, c), its inside and border included: the
/// distance to its plane when p projects inside it, else to the nearest edge. A
/// degenerate triangle (collinear corners) is treated as its edges.
double
pointTriangleDistance(const Eigen::Vector3d& p,
                      const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b,
                      const Eigen::Vector3d& c);

} // namespace crass
