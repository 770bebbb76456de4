#include <crass/core/normal_cone.h>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <cmath>

namespace {

/// Unit normals tilted by `tilt` from `axis`, at `count` azimuths starting at `phase`.
Eigen::Matrix3Xd
ringOfNormals(const Eigen::Vector3d& axis, double tilt, int count, double phase = 0.0)
{
  const Eigen::Vector3d z = axis.normalized();
  const Eigen::Vector3d x = z.unitOrthogonal();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3Xd n(3, count);
  for (int k = 0; k < count; ++k) {
    const double a = phase + 2.0 * EIGEN_PI * k / count;
    n.col(k) = std::cos(tilt) * z + std::sin(tilt) * (std::cos(a) * x + std::sin(a) * y);
  }
  return n;
}

} // namespace

TEST_CASE("narrowestNormalCone finds the axis of a ring of normals", "[normal_cone]")
{
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  // A lopsided ring: many normals on one side pull the mean away, not the cone.
  Eigen::Matrix3Xd ring = ringOfNormals(axis, 0.6, 12);
  Eigen::Matrix3Xd extra = ringOfNormals(axis, 0.6, 240, 0.1).leftCols(40); // one arc, 60 degrees wide
  Eigen::Matrix3Xd all(3, ring.cols() + extra.cols());
  all << ring, extra;
  const crass::NormalCone cone = crass::narrowestNormalCone(all);
  REQUIRE(cone.ok);
  CHECK(std::acos(std::min(1.0, cone.axis.dot(axis))) < 0.03);
  CHECK(cone.half_angle == Approx(0.6).margin(0.02));
  const Eigen::Vector3d mean = all.rowwise().mean().normalized();
  CHECK(std::acos(std::min(1.0, mean.dot(axis))) > 0.1); // the mean would have missed it
}

TEST_CASE("narrowestNormalCone of a fold's two flanks is their bisector", "[normal_cone]")
{
  // Two flanks at 50 degrees either side of z, the second three times as dense.
  Eigen::Matrix3Xd n(3, 40);
  for (int k = 0; k < 40; ++k) {
    const double a = k < 10 ? -50.0 : 50.0;
    const double r = a * EIGEN_PI / 180.0;
    n.col(k) = Eigen::Vector3d(std::sin(r), 0.0, std::cos(r));
  }
  const crass::NormalCone cone = crass::narrowestNormalCone(n);
  REQUIRE(cone.ok);
  CHECK(cone.axis.z() > std::cos(0.02));
  CHECK(cone.half_angle * 180.0 / EIGEN_PI == Approx(50.0).margin(1.0));
}

TEST_CASE("narrowestNormalCone trims a few flipped normals and refuses a sphere of them", "[normal_cone]")
{
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitY();
  Eigen::Matrix3Xd n = ringOfNormals(axis, 0.4, 40);
  n.col(3) = -axis;
  n.col(17) = -n.col(17);
  CHECK_FALSE(crass::narrowestNormalCone(n).ok); // no half-space holds them all
  const crass::NormalCone trimmed = crass::narrowestNormalCone(n, 0.1);
  REQUIRE(trimmed.ok);
  CHECK(trimmed.axis.dot(axis) > std::cos(0.03));
  CHECK(trimmed.half_angle == Approx(0.4).margin(0.02));

  // Normals in every direction (a closed surface's): no cone.
  Eigen::Matrix3Xd sphere(3, 6);
  sphere << 1, -1, 0, 0, 0, 0, 0, 0, 1, -1, 0, 0, 0, 0, 0, 0, 1, -1;
  CHECK_FALSE(crass::narrowestNormalCone(sphere).ok);
  CHECK_FALSE(crass::narrowestNormalCone(Eigen::Matrix3Xd(3, 0)).ok);
  // Zero and non-finite columns are skipped.
  Eigen::Matrix3Xd partial = ringOfNormals(axis, 0.2, 8);
  partial.col(0).setZero();
  partial.col(1) = Eigen::Vector3d::Constant(std::nan(""));
  const crass::NormalCone c = crass::narrowestNormalCone(partial);
  REQUIRE(c.ok);
  CHECK(c.half_angle <= 0.2 * 1.01);
}
