#include <crass/core/patch_sampling.h>
#include <crass/core/point_in_polygon.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>
#include <vector>

namespace {

// A patch whose local xy is the domain's planar (u, v) mapping and whose height is the
// plane z = z0 + gx x + gy y (a plane, so any degree reproduces it exactly).
crass::BezierPatch
planarPatch(const crass::UvDomain& domain, int degree, double z0, double gx, double gy)
{
  Eigen::Matrix3Xd cp(3, (degree + 1) * (degree + 1));
  for (int i = 0; i <= degree; ++i)
    for (int j = 0; j <= degree; ++j) {
      const Eigen::Vector2d xy = domain.toXy(Eigen::Vector2d(double(i) / degree, double(j) / degree));
      cp.col(i * (degree + 1) + j) << xy, z0 + gx * xy.x() + gy * xy.y();
    }
  return crass::BezierPatch(degree, degree, cp);
}

double
polygonArea(const Eigen::Matrix2Xd& polygon)
{
  double twice = 0.0;
  for (Eigen::Index k = 0; k < polygon.cols(); ++k) {
    const Eigen::Vector2d a = polygon.col(k), b = polygon.col((k + 1) % polygon.cols());
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return std::abs(twice) / 2.0;
}

// Largest distance from a sample to its nearest other sample.
double
largestNearestNeighbourDistance(const Eigen::Matrix3Xd& positions)
{
  double worst = 0.0;
  for (Eigen::Index a = 0; a < positions.cols(); ++a) {
    double nearest = 1e300;
    for (Eigen::Index b = 0; b < positions.cols(); ++b)
      if (a != b)
        nearest = std::min(nearest, (positions.col(a) - positions.col(b)).head<2>().norm());
    worst = std::max(worst, nearest);
  }
  return worst;
}

crass::UvDomain
domain10()
{
  crass::UvDomain domain;
  domain.min = Eigen::Vector2d(0.0, 0.0);
  domain.max = Eigen::Vector2d(10.0, 10.0);
  return domain;
}

} // namespace

TEST_CASE("samplePatchInPolygon of a flat patch inside a square", "[patch_sampling]")
{
  const crass::UvDomain domain = domain10();
  const crass::BezierPatch patch = planarPatch(domain, 3, 2.0, 0.0, 0.0);
  Eigen::Matrix2Xd square(2, 4);
  square << 2.0, 8.0, 8.0, 2.0, //
      2.0, 2.0, 8.0, 8.0;
  const double step = 1.0;
  const crass::PatchSamples s = crass::samplePatchInPolygon(patch, domain, square, step);

  REQUIRE(s.positions.cols() == s.normals.cols());
  REQUIRE(s.positions.cols() > 0);
  for (Eigen::Index k = 0; k < s.positions.cols(); ++k) {
    INFO("sample " << k << " at " << s.positions.col(k).transpose());
    CHECK(crass::pointInPolygon(square, Eigen::Vector2d(s.positions.col(k).head<2>())));
    CHECK(s.positions(2, k) == Approx(2.0));
    CHECK(s.normals.col(k).norm() == Approx(1.0));
    CHECK(s.normals.col(k).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  }
  CHECK(largestNearestNeighbourDistance(s.positions) <= step + 1e-12);
  // The 6 x 6 square holds about 36 samples of a unit grid.
  const double expected = polygonArea(square) / (step * step);
  CHECK(std::abs(double(s.positions.cols()) - expected) <= 0.15 * expected);
}

TEST_CASE("samplePatchInPolygon inside a rotated square and a triangle", "[patch_sampling]")
{
  const crass::UvDomain domain = domain10();
  // A tilted plane: normals are the plane's unit normal, positions on the plane.
  const double gx = 0.3, gy = -0.2;
  const crass::BezierPatch patch = planarPatch(domain, 2, 1.0, gx, gy);
  const Eigen::Vector3d plane_normal = Eigen::Vector3d(-gx, -gy, 1.0).normalized();

  // Vertices off the sample grids, so that no sample lies on a border: a square of
  // side 4 sqrt(2) rotated by 45 degrees, and a right triangle.
  Eigen::Matrix2Xd diamond(2, 4);
  diamond << 5.23, 9.23, 5.23, 1.23, //
      0.91, 4.91, 8.91, 4.91;
  Eigen::Matrix2Xd triangle(2, 3);
  triangle << 0.71, 9.33, 0.71, //
      0.82, 0.82, 9.44;

  for (double step : {1.0, 0.5, 0.3}) {
    for (const Eigen::Matrix2Xd& polygon : {diamond, triangle}) {
      INFO("step " << step << ", polygon with " << polygon.cols() << " vertices");
      const crass::PatchSamples s = crass::samplePatchInPolygon(patch, domain, polygon, step);
      REQUIRE(s.positions.cols() == s.normals.cols());
      REQUIRE(s.positions.cols() > 3);
      for (Eigen::Index k = 0; k < s.positions.cols(); ++k) {
        const Eigen::Vector3d p = s.positions.col(k);
        CHECK(crass::pointInPolygon(polygon, Eigen::Vector2d(p.head<2>())));
        CHECK(p.z() == Approx(1.0 + gx * p.x() + gy * p.y()).margin(1e-12));
        CHECK((s.normals.col(k) - plane_normal).norm() < 1e-12);
      }
      CHECK(largestNearestNeighbourDistance(s.positions) <= step + 1e-12);
      const double expected = polygonArea(polygon) / (step * step);
      CHECK(std::abs(double(s.positions.cols()) - expected) <= 0.15 * expected);
    }
  }
}

TEST_CASE("samplePatchInPolygon: grid spacing and centring", "[patch_sampling]")
{
  // A non-square domain whose sides are not multiples of the step: the spacing shrinks
  // to fit, stays at most the step, and the grid is centred.
  crass::UvDomain domain;
  domain.min = Eigen::Vector2d(-3.0, 1.0);
  domain.max = Eigen::Vector2d(4.3, 3.5);
  const crass::BezierPatch patch = planarPatch(domain, 1, 0.0, 0.0, 0.0);
  Eigen::Matrix2Xd everything(2, 4);      // a polygon around the whole domain
  everything << -10.0, 10.0, 10.0, -10.0, //
      -10.0, -10.0, 10.0, 10.0;
  const double step = 0.8;
  const crass::PatchSamples s = crass::samplePatchInPolygon(patch, domain, everything, step);

  std::vector<double> xs, ys;
  for (Eigen::Index k = 0; k < s.positions.cols(); ++k) {
    xs.push_back(s.positions(0, k));
    ys.push_back(s.positions(1, k));
  }
  auto distinct = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }), v.end());
    return v;
  };
  const std::vector<double> gx = distinct(xs), gy = distinct(ys);
  REQUIRE(gx.size() >= 2);
  REQUIRE(gy.size() >= 2);
  CHECK(gx.size() * gy.size() == std::size_t(s.positions.cols()));
  for (const auto& [g, lo, hi] : {std::tuple<std::vector<double>, double, double>{gx, -3.0, 4.3}, {gy, 1.0, 3.5}}) {
    const double spacing = g[1] - g[0];
    CHECK(spacing <= step + 1e-12);
    for (std::size_t k = 1; k < g.size(); ++k)
      CHECK(g[k] - g[k - 1] == Approx(spacing).margin(1e-9));
    // Centred: the same margin on both sides, half a spacing.
    CHECK(g.front() - lo == Approx(hi - g.back()).margin(1e-9));
    CHECK(g.front() - lo == Approx(spacing / 2.0).margin(1e-9));
    // No coarser than needed: one fewer sample would exceed the step.
    CHECK((hi - lo) / double(g.size() - 1) > step);
  }
}

TEST_CASE("samplePatchInPolygon with nothing to sample", "[patch_sampling]")
{
  const crass::UvDomain domain = domain10();
  const crass::BezierPatch patch = planarPatch(domain, 2, 0.0, 0.0, 0.0);
  Eigen::Matrix2Xd far(2, 3);
  far << 20.0, 30.0, 20.0, //
      20.0, 20.0, 30.0;
  CHECK(crass::samplePatchInPolygon(patch, domain, far, 1.0).positions.cols() == 0);

  Eigen::Matrix2Xd square(2, 4);
  square << 2.0, 8.0, 8.0, 2.0, //
      2.0, 2.0, 8.0, 8.0;
  for (double bad_step : {0.0, -1.0, std::nan("")}) {
    const crass::PatchSamples s = crass::samplePatchInPolygon(patch, domain, square, bad_step);
    CHECK(s.positions.cols() == 0);
    CHECK(s.normals.cols() == 0);
  }
  CHECK(crass::samplePatchInPolygon(patch, domain, square.leftCols(2), 1.0).positions.cols() == 0);
}

TEST_CASE("rectangleBorderPoints lie evenly on the border", "[patch_sampling]")
{
  crass::UvDomain domain;
  domain.min = Eigen::Vector2d(-1.0, 2.0);
  domain.max = Eigen::Vector2d(5.0, 4.0);
  const double w = 6.0, h = 2.0, perimeter = 2.0 * (w + h);

  // Arc length of a border point, counter-clockwise from domain.min.
  auto arc = [&](const Eigen::Vector2d& p) {
    const double x = p.x() - domain.min.x(), y = p.y() - domain.min.y();
    if (std::abs(y) < 1e-9)
      return x;
    if (std::abs(x - w) < 1e-9)
      return w + y;
    if (std::abs(y - h) < 1e-9)
      return w + h + (w - x);
    return 2.0 * w + h + (h - y);
  };

  for (int count : {1, 2, 3, 7, 16, 40, 101}) {
    INFO("count " << count);
    const Eigen::Matrix2Xd pts = crass::rectangleBorderPoints(domain, count);
    REQUIRE(pts.cols() == count);
    const double spacing = perimeter / count;
    std::vector<double> s;
    for (int k = 0; k < count; ++k) {
      const Eigen::Vector2d p = pts.col(k);
      INFO("point " << k << " at " << p.transpose());
      // On the border: inside the closed rectangle, and on one of its sides.
      CHECK(p.x() >= domain.min.x() - 1e-12);
      CHECK(p.x() <= domain.max.x() + 1e-12);
      CHECK(p.y() >= domain.min.y() - 1e-12);
      CHECK(p.y() <= domain.max.y() + 1e-12);
      const double side_distance = std::min({std::abs(p.x() - domain.min.x()), std::abs(p.x() - domain.max.x()),
                                             std::abs(p.y() - domain.min.y()), std::abs(p.y() - domain.max.y())});
      CHECK(side_distance < 1e-12);
      s.push_back(arc(p));
    }
    // The first point is half a spacing from the min corner, along the border.
    CHECK(std::min(s[0], perimeter - s[0]) == Approx(spacing / 2.0).margin(1e-9));
    // Consecutive points are one spacing apart along the border, all in one direction.
    const double direction = count > 1 && std::fmod(s[1] - s[0] + perimeter, perimeter) > perimeter / 2.0 ? -1.0 : 1.0;
    for (int k = 1; k < count; ++k) {
      const double step = std::fmod(direction * (s[k] - s[k - 1]) + 2.0 * perimeter, perimeter);
      CHECK(step == Approx(spacing).margin(1e-9));
    }
  }

  SECTION("a square domain, four points: one at the middle of each side")
  {
    crass::UvDomain square;
    square.min = Eigen::Vector2d(0.0, 0.0);
    square.max = Eigen::Vector2d(2.0, 2.0);
    const Eigen::Matrix2Xd pts = crass::rectangleBorderPoints(square, 4);
    std::vector<std::pair<double, double>> got;
    for (int k = 0; k < 4; ++k)
      got.emplace_back(pts(0, k), pts(1, k));
    std::sort(got.begin(), got.end());
    const std::vector<std::pair<double, double>> expected = {{0.0, 1.0}, {1.0, 0.0}, {1.0, 2.0}, {2.0, 1.0}};
    REQUIRE(got.size() == expected.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
      CHECK(got[k].first == Approx(expected[k].first).margin(1e-12));
      CHECK(got[k].second == Approx(expected[k].second).margin(1e-12));
    }
  }

  SECTION("no points")
  {
    CHECK(crass::rectangleBorderPoints(domain, 0).cols() == 0);
    CHECK(crass::rectangleBorderPoints(domain, -3).cols() == 0);
  }
}
