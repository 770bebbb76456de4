#include <crass/core/dome_chart.h>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

namespace {

constexpr double kPi = EIGEN_PI;

/// A cap of half-angle `a` of the sphere of radius `r` round `centre`, about the
/// direction `up`, with outward normals (inward when `inward`).
void
sphereCap(const Eigen::Vector3d& centre,
          double r,
          const Eigen::Vector3d& up,
          double a,
          bool inward,
          Eigen::Matrix3Xd& points,
          Eigen::Matrix3Xd& normals)
{
  const Eigen::Vector3d e1 = up.unitOrthogonal();
  const Eigen::Vector3d e2 = up.cross(e1);
  std::vector<Eigen::Vector3d> p, n;
  for (double theta = 0.02; theta <= a; theta += 0.04)
    for (double phi = 0.0; phi < 2.0 * kPi; phi += 0.1) {
      const Eigen::Vector3d d = std::cos(theta) * up + std::sin(theta) * (std::cos(phi) * e1 + std::sin(phi) * e2);
      p.push_back(centre + r * d);
      n.push_back(inward ? Eigen::Vector3d(-d) : d);
    }
  points.resize(3, static_cast<Eigen::Index>(p.size()));
  normals.resize(3, static_cast<Eigen::Index>(p.size()));
  for (std::size_t k = 0; k < p.size(); ++k) {
    points.col(static_cast<Eigen::Index>(k)) = p[k];
    normals.col(static_cast<Eigen::Index>(k)) = n[k];
  }
}

crass::DomeChart
someChart()
{
  crass::DomeChart chart;
  chart.centre = Eigen::Vector3d(3.0, -2.0, 7.0);
  chart.axis = Eigen::Vector3d(0.2, 0.9, -0.4).normalized();
  chart.e1 = chart.axis.unitOrthogonal();
  chart.e2 = chart.axis.cross(chart.e1);
  chart.radius = 50.0;
  return chart;
}

} // namespace

TEST_CASE("a dome chart maps the world to itself and a sphere round its centre to z = 0", "[dome_chart]")
{
  for (const double side : {1.0, -1.0}) {
    crass::DomeChart chart = someChart();
    chart.side = side;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int k = 0; k < 200; ++k) {
      // Any point within 150 degrees of the axis, at distances 10-90.
      const Eigen::Vector3d chart_point(unit(rng) * 2.5 * chart.radius / std::sqrt(2.0),
                                        unit(rng) * 2.5 * chart.radius / std::sqrt(2.0), 40.0 * unit(rng));
      const Eigen::Vector3d world = chart.toWorld(chart_point);
      const Eigen::Vector3d back = chart.toChart(world);
      REQUIRE((back - chart_point).norm() < 1e-9 * chart.radius);
      // The distance from the centre is the radius plus side * z.
      CHECK(std::abs((world - chart.centre).norm() - (chart.radius + side * chart_point.z())) < 1e-9);
    }
    // On the axis, and lengths along a meridian are arc lengths of the sphere.
    CHECK((chart.toWorld(Eigen::Vector3d::Zero()) - (chart.centre + chart.radius * chart.axis)).norm() < 1e-12);
    const Eigen::Vector3d a = chart.toWorld(Eigen::Vector3d(10.0, 0.0, 0.0));
    const Eigen::Vector3d b = chart.toWorld(Eigen::Vector3d(30.0, 0.0, 0.0));
    const double angle = std::acos((a - chart.centre).normalized().dot((b - chart.centre).normalized()));
    CHECK(std::abs(angle * chart.radius - 20.0) < 1e-9);
  }
}

TEST_CASE("a dome chart's slopes and normals agree with the surface they describe", "[dome_chart]")
{
  for (const double side : {1.0, -1.0}) {
    crass::DomeChart chart = someChart();
    chart.side = side;
    // The height field z = f(x, y) = 0.002 x^2 - 0.1 y + 3 sin(x / 20); its world
    // tangents by central differences, its normal their cross product.
    const auto f = [](double x, double y) { return 0.002 * x * x - 0.1 * y + 3.0 * std::sin(x / 20.0); };
    const auto fx = [](double x, double) { return 0.004 * x + 0.15 * std::cos(x / 20.0); };
    const auto fy = [](double, double) { return -0.1; };
    for (const Eigen::Vector2d& xy : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(12.0, -30.0),
                                      Eigen::Vector2d(-45.0, 20.0), Eigen::Vector2d(60.0, 55.0)}) {
      const Eigen::Vector3d q(xy.x(), xy.y(), f(xy.x(), xy.y()));
      const double h = 1e-5;
      const Eigen::Vector3d tx = chart.toWorld(Eigen::Vector3d(xy.x() + h, xy.y(), f(xy.x() + h, xy.y()))) -
                                 chart.toWorld(Eigen::Vector3d(xy.x() - h, xy.y(), f(xy.x() - h, xy.y())));
      const Eigen::Vector3d ty = chart.toWorld(Eigen::Vector3d(xy.x(), xy.y() + h, f(xy.x(), xy.y() + h))) -
                                 chart.toWorld(Eigen::Vector3d(xy.x(), xy.y() - h, f(xy.x(), xy.y() - h)));
      Eigen::Vector3d expected = tx.cross(ty).normalized();
      const Eigen::Vector3d outward = side * (chart.toWorld(q) - chart.centre).normalized(); // chart +z
      if (expected.dot(outward) < 0.0)
        expected = -expected;
      const Eigen::Vector2d slopes(fx(xy.x(), xy.y()), fy(xy.x(), xy.y()));
      const Eigen::Vector3d normal = chart.slopesToNormal(q, slopes);
      INFO("side " << side << " at " << xy.transpose());
      CHECK((normal - expected).norm() < 1e-6);
      Eigen::Vector2d back;
      REQUIRE(chart.normalToSlopes(q, -normal, back)); // the normal's side does not matter
      CHECK((back - slopes).norm() < 1e-9);
    }
    // A normal across the direction of the centre gives no slope.
    Eigen::Vector2d slopes;
    CHECK_FALSE(chart.normalToSlopes(Eigen::Vector3d::Zero(), chart.e1, slopes));
  }
}

TEST_CASE("fitDomeChart finds the centre of a dome or a bowl from its normals", "[dome_chart]")
{
  const Eigen::Vector3d centre(10.0, 20.0, -5.0);
  const Eigen::Vector3d up = Eigen::Vector3d(1.0, -2.0, 2.0).normalized();
  for (const bool inward : {false, true}) {
    Eigen::Matrix3Xd points, normals;
    sphereCap(centre, 60.0, up, 0.9, inward, points, normals);
    // Every tenth normal a stray (a noisy rim): the second solve drops them.
    std::mt19937 rng(3);
    std::normal_distribution<double> gauss;
    for (Eigen::Index k = 0; k < points.cols(); k += 10)
      normals.col(k) = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
    const Eigen::Vector3d toward = centre + 60.0 * std::cos(0.9) * up; // the rim's centroid, say
    crass::DomeChart chart;
    REQUIRE(crass::fitDomeChart(points, normals, toward, 5.0, chart));
    INFO((inward ? "bowl" : "dome") << ": centre " << chart.centre.transpose());
    CHECK((chart.centre - centre).norm() < 0.05 * 60.0);
    CHECK(chart.side == (inward ? -1.0 : 1.0));
    CHECK((chart.axis - up).norm() < 0.05);
    CHECK(std::abs(chart.e1.dot(chart.axis)) < 1e-12);
    CHECK(std::abs(chart.e2.dot(chart.axis.cross(chart.e1)) - 1.0) < 1e-12);
  }
  // A flat patch: the normal lines are parallel and meet nowhere.
  Eigen::Matrix3Xd points(3, 100), normals(3, 100);
  for (Eigen::Index k = 0; k < 100; ++k) {
    points.col(k) = Eigen::Vector3d(double(k % 10), double(k / 10), 0.0);
    normals.col(k) = Eigen::Vector3d::UnitZ();
  }
  crass::DomeChart chart;
  CHECK_FALSE(crass::fitDomeChart(points, normals, Eigen::Vector3d(5.0, 5.0, 0.0), 1.0, chart));
  // Too few normals, and a centre nearer the cavity than the radius asked for.
  CHECK_FALSE(crass::fitDomeChart(points.leftCols(5), normals.leftCols(5), Eigen::Vector3d::Zero(), 1.0, chart));
  Eigen::Matrix3Xd cap_points, cap_normals;
  sphereCap(centre, 60.0, up, 0.9, false, cap_points, cap_normals);
  CHECK_FALSE(crass::fitDomeChart(cap_points, cap_normals, centre + 60.0 * up, 61.0, chart));
}
