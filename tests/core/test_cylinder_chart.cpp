#include <crass/core/cylinder_chart.h>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <cmath>

namespace {

/// Points and outward normals on a cylinder of radius 40 round the axis through
/// (5, -3, 0) along (0, 0.6, 0.8), over the angles [-a, a] and heights [-20, 20].
void
cylinderBand(double a, Eigen::Matrix3Xd& points, Eigen::Matrix3Xd& normals)
{
  const Eigen::Vector3d axis = Eigen::Vector3d(0.0, 0.6, 0.8);
  const Eigen::Vector3d u = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d v = axis.cross(u);
  const Eigen::Vector3d centre(5.0, -3.0, 0.0);
  std::vector<Eigen::Vector3d> p, n;
  for (double t = -20.0; t <= 20.0; t += 2.0)
    for (double theta = -a; theta <= a; theta += 0.05) {
      const Eigen::Vector3d radial = std::cos(theta) * u + std::sin(theta) * v;
      p.push_back(centre + t * axis + 40.0 * radial);
      n.push_back(radial);
    }
  points.resize(3, static_cast<Eigen::Index>(p.size()));
  normals.resize(3, static_cast<Eigen::Index>(p.size()));
  for (std::size_t k = 0; k < p.size(); ++k) {
    points.col(static_cast<Eigen::Index>(k)) = p[k];
    normals.col(static_cast<Eigen::Index>(k)) = n[k];
  }
}

} // namespace

TEST_CASE("fitCylinderChart finds a cylinder's axis and radius from a band on it", "[cylinder_chart]")
{
  Eigen::Matrix3Xd points, normals;
  cylinderBand(1.0, points, normals);
  crass::CylinderChart chart;
  const Eigen::Vector3d cavity(45.0, -3.0, 0.0); // on the cylinder, at theta = 0
  REQUIRE(crass::fitCylinderChart(points, normals, cavity, chart));
  CHECK(std::abs(chart.axis.dot(Eigen::Vector3d(0.0, 0.6, 0.8))) == Approx(1.0).margin(1e-9));
  CHECK(chart.radius == Approx(40.0).epsilon(1e-9));

  // The cavity sits at the chart's origin; every band point has height 0, and the
  // chart round-trips.
  CHECK(chart.toChart(cavity).norm() < 1e-9);
  for (Eigen::Index k = 0; k < points.cols(); ++k) {
    const Eigen::Vector3d c = chart.toChart(points.col(k));
    CHECK(std::abs(c.z()) < 1e-9);
    CHECK((chart.toWorld(c) - points.col(k)).norm() < 1e-9);
    Eigen::Vector2d slopes;
    REQUIRE(chart.normalToSlopes(c, normals.col(k), slopes));
    CHECK(slopes.norm() < 1e-9); // the cylinder is flat in its own chart
  }
}

TEST_CASE("fitCylinderChart refuses a band whose normals single out no axis", "[cylinder_chart]")
{
  // A spherical cap: normals spread in both directions.
  std::vector<Eigen::Vector3d> p;
  for (double a = -0.8; a <= 0.8; a += 0.1)
    for (double b = -0.8; b <= 0.8; b += 0.1)
      p.push_back(Eigen::Vector3d(std::sin(a), std::sin(b), 1.0).normalized());
  Eigen::Matrix3Xd points(3, static_cast<Eigen::Index>(p.size()));
  for (std::size_t k = 0; k < p.size(); ++k)
    points.col(static_cast<Eigen::Index>(k)) = 50.0 * p[k];
  const Eigen::Matrix3Xd normals = points / 50.0;
  crass::CylinderChart chart;
  CHECK_FALSE(crass::fitCylinderChart(points, normals, Eigen::Vector3d(0.0, 0.0, 50.0), chart));
}
