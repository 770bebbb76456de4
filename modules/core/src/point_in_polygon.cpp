#include <crass/core/point_in_polygon.h>

#include <algorithm>
#include <cmath>

namespace crass {

namespace {
double
distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}
} // namespace

bool
pointInPolygon(const Eigen::Ref<const Eigen::Matrix2Xd>& polygon,
               const Eigen::Vector2d& p,
               double tolerance)
{
  const Eigen::Index n = polygon.cols();
  if (n == 0)
    return false;
  bool inside = false;
  for (Eigen::Index i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d a = polygon.col(i);
    const Eigen::Vector2d b = polygon.col(j);
    if (distanceToSegment(p, a, b) <= tolerance)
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
