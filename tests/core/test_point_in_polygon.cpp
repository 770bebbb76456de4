#include <crass/core/point_in_polygon.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

namespace {

Eigen::Matrix2Xd
reversed(const Eigen::Matrix2Xd& polygon)
{
  return polygon.rowwise().reverse();
}

// Same polygon, vertex list started at another vertex.
Eigen::Matrix2Xd
rotatedStart(const Eigen::Matrix2Xd& polygon, Eigen::Index shift)
{
  const Eigen::Index n = polygon.cols();
  Eigen::Matrix2Xd out(2, n);
  for (Eigen::Index k = 0; k < n; ++k)
    out.col(k) = polygon.col((k + shift) % n);
  return out;
}

// Winding number of a closed polygon around p (non-zero means inside), an independent
// reference for points not on the border.
int
windingNumber(const Eigen::Matrix2Xd& polygon, const Eigen::Vector2d& p)
{
  double total = 0.0;
  const Eigen::Index n = polygon.cols();
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Vector2d a = polygon.col(k) - p;
    const Eigen::Vector2d b = polygon.col((k + 1) % n) - p;
    total += std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
  }
  return static_cast<int>(std::lround(total / (2.0 * EIGEN_PI)));
}

double
distanceToBorder(const Eigen::Matrix2Xd& polygon, const Eigen::Vector2d& p)
{
  double best = 1e300;
  const Eigen::Index n = polygon.cols();
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Vector2d a = polygon.col(k);
    const Eigen::Vector2d ab = polygon.col((k + 1) % n) - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * ab - p).norm());
  }
  return best;
}

Eigen::Matrix2Xd
lShape()
{
  // Counter-clockwise L: the square [0, 2]^2 without its upper right quarter (1, 2]^2.
  Eigen::Matrix2Xd polygon(2, 6);
  polygon << 0.0, 2.0, 2.0, 1.0, 1.0, 0.0, //
      0.0, 0.0, 1.0, 1.0, 2.0, 2.0;
  return polygon;
}

} // namespace

TEST_CASE("point in a convex polygon", "[point_in_polygon]")
{
  Eigen::Matrix2Xd square(2, 4);
  square << 0.0, 1.0, 1.0, 0.0, //
      0.0, 0.0, 1.0, 1.0;
  CHECK(crass::pointInPolygon(square, Eigen::Vector2d(0.5, 0.5)));
  CHECK(crass::pointInPolygon(square, Eigen::Vector2d(0.01, 0.99)));
  CHECK_FALSE(crass::pointInPolygon(square, Eigen::Vector2d(1.5, 0.5)));
  CHECK_FALSE(crass::pointInPolygon(square, Eigen::Vector2d(-0.01, 0.5)));
  CHECK_FALSE(crass::pointInPolygon(square, Eigen::Vector2d(0.5, 1.0 + 1e-9)));

  SECTION("a diamond, with rays through its vertices")
  {
    // Points at the height of the left and right vertices: a crossing-number ray
    // through a vertex must not count it twice.
    Eigen::Matrix2Xd diamond(2, 4);
    diamond << 0.0, 1.0, 0.0, -1.0, //
        -1.0, 0.0, 1.0, 0.0;
    CHECK(crass::pointInPolygon(diamond, Eigen::Vector2d(0.0, 0.0)));
    CHECK(crass::pointInPolygon(diamond, Eigen::Vector2d(0.9, 0.0)));
    CHECK(crass::pointInPolygon(diamond, Eigen::Vector2d(-0.9, 0.0)));
    CHECK_FALSE(crass::pointInPolygon(diamond, Eigen::Vector2d(-2.0, 0.0)));
    CHECK_FALSE(crass::pointInPolygon(diamond, Eigen::Vector2d(2.0, 0.0)));
    CHECK_FALSE(crass::pointInPolygon(diamond, Eigen::Vector2d(-3.0, 1.0)));
    CHECK_FALSE(crass::pointInPolygon(diamond, Eigen::Vector2d(-3.0, -1.0)));
    CHECK_FALSE(crass::pointInPolygon(diamond, Eigen::Vector2d(0.6, 0.6)));
  }
}

TEST_CASE("point in a non-convex polygon", "[point_in_polygon]")
{
  const Eigen::Matrix2Xd l = lShape();
  CHECK(crass::pointInPolygon(l, Eigen::Vector2d(0.5, 0.5)));
  CHECK(crass::pointInPolygon(l, Eigen::Vector2d(1.5, 0.5)));       // lower arm
  CHECK(crass::pointInPolygon(l, Eigen::Vector2d(0.5, 1.5)));       // left arm
  CHECK_FALSE(crass::pointInPolygon(l, Eigen::Vector2d(1.5, 1.5))); // the notch
  CHECK_FALSE(crass::pointInPolygon(l, Eigen::Vector2d(1.01, 1.01)));
  // Rays at the height of the reflex vertex and of the notch's top edge.
  CHECK(crass::pointInPolygon(l, Eigen::Vector2d(0.5, 1.0)));
  CHECK_FALSE(crass::pointInPolygon(l, Eigen::Vector2d(1.5, 1.0 + 1e-6)));
  CHECK_FALSE(crass::pointInPolygon(l, Eigen::Vector2d(-1.0, 1.0)));
  CHECK_FALSE(crass::pointInPolygon(l, Eigen::Vector2d(-1.0, 2.0)));
  CHECK_FALSE(crass::pointInPolygon(l, Eigen::Vector2d(-1.0, 0.0)));
}

TEST_CASE("points on edges and vertices count as inside", "[point_in_polygon]")
{
  const Eigen::Matrix2Xd l = lShape();
  for (Eigen::Index k = 0; k < l.cols(); ++k) {
    INFO("vertex " << k);
    CHECK(crass::pointInPolygon(l, Eigen::Vector2d(l.col(k))));
    // Midpoint and a third of the way along each edge.
    const Eigen::Vector2d a = l.col(k), b = l.col((k + 1) % l.cols());
    CHECK(crass::pointInPolygon(l, Eigen::Vector2d(0.5 * (a + b))));
    CHECK(crass::pointInPolygon(l, Eigen::Vector2d((2.0 * a + b) / 3.0)));
  }

  SECTION("a slanted edge, within the tolerance")
  {
    Eigen::Matrix2Xd triangle(2, 3);
    triangle << 0.0, 3.0, 0.0, //
        0.0, 1.0, 2.0;
    // Edge from (3, 1) to (0, 2): outward normal (1, 3) / sqrt(10).
    const Eigen::Vector2d on_edge(1.5, 1.5);
    const Eigen::Vector2d outward = Eigen::Vector2d(1.0, 3.0).normalized();
    CHECK(crass::pointInPolygon(triangle, on_edge));
    CHECK(crass::pointInPolygon(triangle, Eigen::Vector2d(on_edge + 1e-3 * outward), 1e-2));
    CHECK_FALSE(crass::pointInPolygon(triangle, Eigen::Vector2d(on_edge + 1e-3 * outward)));
    CHECK_FALSE(crass::pointInPolygon(triangle, Eigen::Vector2d(on_edge + 1e-3 * outward), 1e-4));
  }
}

TEST_CASE("point in polygon does not depend on orientation or start vertex", "[point_in_polygon]")
{
  const Eigen::Matrix2Xd l = lShape();
  const Eigen::Matrix2Xd variants[] = {reversed(l), rotatedStart(l, 2), reversed(rotatedStart(l, 5))};
  for (int i = -5; i <= 25; ++i)
    for (int j = -5; j <= 25; ++j) {
      // A grid that includes points on the edges (multiples of 0.1 hit 0, 1 and 2).
      const Eigen::Vector2d p(i * 0.1 + 1e-13 * (i % 3), j * 0.1);
      const bool expected = crass::pointInPolygon(l, p);
      for (const Eigen::Matrix2Xd& v : variants) {
        INFO("p = " << p.transpose());
        CHECK(crass::pointInPolygon(v, p) == expected);
      }
    }
}

TEST_CASE("point in polygon agrees with the winding number", "[point_in_polygon]")
{
  // A random star-shaped (so simple) polygon with 20 vertices, non-convex.
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> radius(0.5, 2.0);
  const int n = 20;
  Eigen::Matrix2Xd star(2, n);
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * EIGEN_PI * k / n;
    const double r = radius(rng);
    star.col(k) << r * std::cos(a), r * std::sin(a);
  }
  std::uniform_real_distribution<double> coord(-2.5, 2.5);
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Eigen::Vector2d p(coord(rng), coord(rng));
    if (distanceToBorder(star, p) < 1e-9)
      continue;
    const bool expected = windingNumber(star, p) != 0;
    INFO("p = " << p.transpose());
    CHECK(crass::pointInPolygon(star, p) == expected);
    CHECK(crass::pointInPolygon(reversed(star), p) == expected);
    (expected ? inside : outside)++;
  }
  // Both answers occurred often.
  CHECK(inside > 300);
  CHECK(outside > 300);
}

TEST_CASE("points far outside", "[point_in_polygon]")
{
  const Eigen::Matrix2Xd l = lShape();
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(1e6, 1e6), Eigen::Vector2d(-1e9, 0.5), Eigen::Vector2d(0.5, -1e9),
                                   Eigen::Vector2d(1e9, 0.5), Eigen::Vector2d(0.5, 1e9)}) {
    INFO("p = " << p.transpose());
    CHECK_FALSE(crass::pointInPolygon(l, p));
  }
  CHECK_FALSE(crass::pointInPolygon(Eigen::Matrix2Xd(2, 0), Eigen::Vector2d(0.0, 0.0)));
}
