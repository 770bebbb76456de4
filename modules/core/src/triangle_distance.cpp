#include <crass/core/triangle_distance.h>

#include "segment_distance.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace crass {

double
pointTriangleDistance(const Eigen::Vector3d& p,
                      const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b,
                      const Eigen::Vector3d& c)
{
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double area2 = n.squaredNorm();
  if (area2 > 0.0) {
    // Barycentric coordinates of the projection, from the sub-triangles' signed areas.
    const Eigen::Vector3d q = p - n.dot(p - a) / area2 * n;
    const double u = (c - b).cross(q - b).dot(n);
    const double v = (a - c).cross(q - c).dot(n);
    const double w = (b - a).cross(q - a).dot(n);
    if (u >= 0.0 && v >= 0.0 && w >= 0.0)
      return std::abs(n.dot(p - a)) / std::sqrt(area2);
  }
  return std::min(
      {detail::segmentDistance(p, a, b), detail::segmentDistance(p, b, c), detail::segmentDistance(p, c, a)});
}

} // namespace crass
