#include <crass/core/convex_hull.h>
#include <crass/core/point_in_polygon.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

namespace {

double
cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

Eigen::Matrix2Xd
hullPolygon(const Eigen::Matrix2Xd& points, const std::vector<int>& hull)
{
  Eigen::Matrix2Xd polygon(2, static_cast<Eigen::Index>(hull.size()));
  for (std::size_t k = 0; k < hull.size(); ++k)
    polygon.col(static_cast<Eigen::Index>(k)) = points.col(hull[k]);
  return polygon;
}

// Indices valid and distinct; every turn strictly left (convex, CCW, no collinear
// vertex).
void
checkStrictlyConvexCcw(const Eigen::Matrix2Xd& points, const std::vector<int>& hull)
{
  REQUIRE(hull.size() >= 3);
  std::set<int> unique(hull.begin(), hull.end());
  CHECK(unique.size() == hull.size());
  for (int idx : hull) {
    CHECK(idx >= 0);
    CHECK(idx < points.cols());
  }
  const std::size_t n = hull.size();
  double twice_area = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d a = points.col(hull[k]);
    const Eigen::Vector2d b = points.col(hull[(k + 1) % n]);
    const Eigen::Vector2d c = points.col(hull[(k + 2) % n]);
    INFO("turn at hull vertex " << (k + 1) % n);
    CHECK(cross(a, b, c) > 0.0);
    twice_area += a.x() * b.y() - a.y() * b.x();
  }
  CHECK(twice_area > 0.0);
}

} // namespace

TEST_CASE("convex hull of a square with interior and edge points", "[convex_hull]")
{
  // Index: 0 interior, 1 corner (0,0), 2 bottom edge, 3 right edge, 4 corner (1,0),
  // 5 interior, 6 corner (0,1), 7 corner (1,1), 8 top edge, 9 left edge.
  Eigen::Matrix2Xd points(2, 10);
  points << 0.5, 0.0, 0.5, 1.0, 1.0, 0.2, 0.0, 1.0, 0.4, 0.0, //
      0.5, 0.0, 0.0, 0.5, 0.0, 0.7, 1.0, 1.0, 1.0, 0.3;
  const std::vector<int> hull = crass::convexHull2d(points);
  REQUIRE(hull.size() == 4);
  checkStrictlyConvexCcw(points, hull);
  CHECK(std::set<int>(hull.begin(), hull.end()) == std::set<int>{1, 4, 6, 7});

  SECTION("the order does not depend on the input order")
  {
    // Reversed columns: same corners, still counter-clockwise.
    const Eigen::Matrix2Xd reversed = points.rowwise().reverse();
    const std::vector<int> hull2 = crass::convexHull2d(reversed);
    REQUIRE(hull2.size() == 4);
    checkStrictlyConvexCcw(reversed, hull2);
    CHECK(std::set<int>(hull2.begin(), hull2.end()) == std::set<int>{9 - 1, 9 - 4, 9 - 6, 9 - 7});
  }
}

TEST_CASE("convex hull with many collinear points on every edge", "[convex_hull]")
{
  // A 6 x 4 grid of integer points: the hull is the four corners.
  Eigen::Matrix2Xd points(2, 24);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 4; ++j)
      points.col(i * 4 + j) << i, j;
  const std::vector<int> hull = crass::convexHull2d(points);
  REQUIRE(hull.size() == 4);
  checkStrictlyConvexCcw(points, hull);
  std::set<int> got(hull.begin(), hull.end());
  CHECK(got == std::set<int>{0, 3, 20, 23});
}

TEST_CASE("convex hull with duplicated points", "[convex_hull]")
{
  // A triangle whose vertices each appear three times, plus a duplicated interior point.
  const Eigen::Vector2d a(0.0, 0.0), b(4.0, 0.0), c(1.0, 3.0), inside(1.5, 1.0);
  Eigen::Matrix2Xd points(2, 11);
  points << a, b, c, inside, c, b, a, inside, a, c, b;
  const std::vector<int> hull = crass::convexHull2d(points);
  REQUIRE(hull.size() == 3);
  checkStrictlyConvexCcw(points, hull);
  std::vector<Eigen::Vector2d> vertices;
  for (int idx : hull)
    vertices.push_back(points.col(idx));
  for (const Eigen::Vector2d& v : {a, b, c})
    CHECK(std::count(vertices.begin(), vertices.end(), v) == 1);
}

TEST_CASE("convex hull of fewer than three distinct points", "[convex_hull]")
{
  SECTION("none")
  {
    CHECK(crass::convexHull2d(Eigen::Matrix2Xd(2, 0)).empty());
  }

  SECTION("one")
  {
    Eigen::Matrix2Xd points(2, 1);
    points << 3.0, 4.0;
    CHECK(crass::convexHull2d(points) == std::vector<int>{0});
  }

  SECTION("two")
  {
    Eigen::Matrix2Xd points(2, 2);
    points << 3.0, -1.0, //
        4.0, 2.0;
    std::vector<int> hull = crass::convexHull2d(points);
    std::sort(hull.begin(), hull.end());
    CHECK(hull == std::vector<int>{0, 1});
  }

  SECTION("one point repeated")
  {
    Eigen::Matrix2Xd points(2, 5);
    points.colwise() = Eigen::Vector2d(1.0, 1.0);
    const std::vector<int> hull = crass::convexHull2d(points);
    REQUIRE(hull.size() == 1);
    CHECK(hull[0] >= 0);
    CHECK(hull[0] < 5);
  }

  SECTION("two points repeated")
  {
    Eigen::Matrix2Xd points(2, 6);
    points << 0.0, 2.0, 0.0, 2.0, 2.0, 0.0, //
        1.0, 5.0, 1.0, 5.0, 5.0, 1.0;
    const std::vector<int> hull = crass::convexHull2d(points);
    REQUIRE(hull.size() == 2);
    CHECK(points.col(hull[0]) != points.col(hull[1]));
  }
}

TEST_CASE("convex hull of collinear points is the segment's two ends", "[convex_hull]")
{
  Eigen::Matrix2Xd points(2, 7);
  for (int k = 0; k < 7; ++k)
    points.col(k) << 1.0 + 2.0 * ((k * 3) % 7), -1.0 + ((k * 3) % 7);
  // k * 3 mod 7 visits 0..6: the ends (1, -1) and (13, 5) are k = 0 and k = 2.
  std::vector<int> hull = crass::convexHull2d(points);
  std::sort(hull.begin(), hull.end());
  CHECK(hull == std::vector<int>{0, 2});
}

TEST_CASE("convex hull of random points contains them all", "[convex_hull]")
{
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> d(-5.0, 5.0);
  std::normal_distribution<double> g(0.0, 2.0);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 3 + trial * 7;
    Eigen::Matrix2Xd points(2, n);
    for (int k = 0; k < n; ++k) {
      if (trial % 2 == 0)
        points.col(k) << d(rng), d(rng);
      else
        points.col(k) << g(rng), 0.3 * g(rng);
    }
    INFO("trial " << trial << ", n = " << n);
    const std::vector<int> hull = crass::convexHull2d(points);
    checkStrictlyConvexCcw(points, hull);
    const Eigen::Matrix2Xd polygon = hullPolygon(points, hull);
    for (int k = 0; k < n; ++k) {
      INFO("point " << k);
      CHECK(crass::pointInPolygon(polygon, points.col(k), 1e-9));
    }
  }
}

TEST_CASE("convex hull of points on a circle keeps every point", "[convex_hull]")
{
  const int n = 37;
  Eigen::Matrix2Xd points(2, n);
  // Shuffled order around the circle.
  for (int k = 0; k < n; ++k) {
    const double angle = 2.0 * EIGEN_PI * ((k * 10) % n) / n;
    points.col(k) << 2.0 + 3.0 * std::cos(angle), -1.0 + 3.0 * std::sin(angle);
  }
  const std::vector<int> hull = crass::convexHull2d(points);
  REQUIRE(hull.size() == std::size_t(n));
  checkStrictlyConvexCcw(points, hull);
}
