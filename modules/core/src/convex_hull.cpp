#include <crass/core/convex_hull.h>

#include <algorithm>
#include <numeric>

namespace crass {

namespace {
double
cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}
} // namespace

std::vector<int>
convexHull2d(const Eigen::Ref<const Eigen::Matrix2Xd>& points)
{
  const int n = static_cast<int>(points.cols());
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (points(0, a) != points(0, b))
      return points(0, a) < points(0, b);
    if (points(1, a) != points(1, b))
      return points(1, a) < points(1, b);
    return a < b;
  });
  // Drop exact duplicates so they cannot become two hull vertices.
  order.erase(std::unique(order.begin(), order.end(), [&](int a, int b) { return points.col(a) == points.col(b); }),
              order.end());
  if (order.size() < 3)
    return order;

  std::vector<int> hull(2 * order.size());
  std::size_t k = 0;
  for (int idx : order) { // lower chain
    while (k >= 2 && cross(points.col(hull[k - 2]), points.col(hull[k - 1]), points.col(idx)) <= 0.0)
      --k;
    hull[k++] = idx;
  }
  const std::size_t lower_size = k + 1;
  for (auto it = order.rbegin() + 1; it != order.rend(); ++it) { // upper chain
    while (k >= lower_size && cross(points.col(hull[k - 2]), points.col(hull[k - 1]), points.col(*it)) <= 0.0)
      --k;
    hull[k++] = *it;
  }
  hull.resize(k - 1); // the last vertex repeats the first
  return hull;
}

} // namespace crass
