#include <crass/core/point_in_polygon.h>

#include "segment_distance.h"

#include <algorithm>
#include <cmath>

namespace crass {

bool
pointInPolygon(const Eigen::Ref<const Eigen::Matrix2Xd>& polygon, const Eigen::Vector2d& p, double tolerance)
{
  const Eigen::Index n = polygon.cols();
  if (n == 0)
    return false;
  bool inside = false;
  for (Eigen::Index i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d a = polygon.col(i);
    const Eigen::Vector2d b = polygon.col(j);
    if (detail::segmentDistance<Eigen::Vector2d>(p, a, b) <= tolerance)
      return true;
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x_cross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x_cross)
        inside = !inside;
    }
  }
  return inside;
}

} // namespace crass
