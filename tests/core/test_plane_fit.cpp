#include <crass/core/plane_fit.h>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

namespace {

// Angle between two lines (directions up to sign), radians.
double
lineAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const double c = std::abs(a.normalized().dot(b.normalized()));
  return std::acos(std::min(1.0, c));
}

void
checkFrame(const crass::Plane& plane)
{
  const Eigen::Matrix3d gram = plane.axes.transpose() * plane.axes;
  CHECK((gram - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(plane.axes.determinant() == Approx(1.0).margin(1e-12));
  CHECK(plane.axes.col(0).cross(plane.axes.col(1)).isApprox(plane.axes.col(2), 1e-12));
  CHECK(plane.normal().isApprox(plane.axes.col(2)));
  CHECK(plane.variances(0) >= plane.variances(1));
  CHECK(plane.variances(1) >= plane.variances(2));
}

struct TiltedSample {
  Eigen::Vector3d centre;
  Eigen::Vector3d normal;
  Eigen::Vector3d long_axis; // in-plane direction of the largest spread
  Eigen::Matrix3Xd points;
};

// Points of a tilted plane: spread 10 along long_axis, 3 across, noise `noise` along the
// normal.
TiltedSample
tiltedPlane(int n, double noise, unsigned seed)
{
  TiltedSample s;
  s.centre = Eigen::Vector3d(4.0, -2.0, 7.5);
  const Eigen::Matrix3d rotation = (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, -0.5).normalized()) *
                                    Eigen::AngleAxisd(-0.4, Eigen::Vector3d::UnitZ()))
                                       .toRotationMatrix();
  s.long_axis = rotation.col(0);
  const Eigen::Vector3d short_axis = rotation.col(1);
  s.normal = rotation.col(2);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> a(-10.0, 10.0), b(-3.0, 3.0);
  std::normal_distribution<double> z(0.0, noise);
  s.points.resize(3, n);
  for (int k = 0; k < n; ++k)
    s.points.col(k) = s.centre + a(rng) * s.long_axis + b(rng) * short_axis + z(rng) * s.normal;
  return s;
}

} // namespace

TEST_CASE("plane fit of a noisy tilted plane", "[plane_fit]")
{
  const TiltedSample s = tiltedPlane(2000, 0.01, 42);
  const crass::Plane plane = crass::fitPlane(s.points);

  CHECK(plane.centroid.isApprox(s.points.rowwise().mean(), 1e-12));
  // The sample is centred on s.centre up to the sampling error of the mean.
  CHECK((plane.centroid - s.centre).norm() < 0.5);
  CHECK(lineAngle(plane.normal(), s.normal) < 0.2 * EIGEN_PI / 180.0);
  CHECK(lineAngle(plane.axes.col(0), s.long_axis) < 2.0 * EIGEN_PI / 180.0);
  checkFrame(plane);

  // Variances: uniform on [-10, 10] is 100/3, on [-3, 3] is 3, the noise 1e-4.
  CHECK(plane.variances(0) == Approx(100.0 / 3.0).epsilon(0.1));
  CHECK(plane.variances(1) == Approx(3.0).epsilon(0.1));
  CHECK(plane.variances(2) == Approx(1e-4).epsilon(0.2));

  // Every point is close to the fitted plane.
  const Eigen::VectorXd heights = ((s.points.colwise() - plane.centroid).transpose() * plane.normal()).cwiseAbs();
  CHECK(heights.maxCoeff() < 0.1);
}

TEST_CASE("plane fit of exact points recovers the plane exactly", "[plane_fit]")
{
  const TiltedSample s = tiltedPlane(50, 0.0, 5);
  const crass::Plane plane = crass::fitPlane(s.points);
  CHECK(lineAngle(plane.normal(), s.normal) < 1e-9);
  CHECK(plane.variances(2) == Approx(0.0).margin(1e-12));
  CHECK(std::abs((plane.centroid - s.centre).dot(s.normal)) < 1e-12);
  checkFrame(plane);
}

TEST_CASE("plane fit frames are right-handed for many orientations", "[plane_fit]")
{
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Matrix3Xd points(3, 30);
    for (int k = 0; k < points.cols(); ++k)
      points.col(k) << 5.0 * u(rng), 2.0 * u(rng), 0.1 * u(rng);
    const Eigen::Matrix3d rotation = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
    const crass::Plane plane = crass::fitPlane(Eigen::Matrix3Xd(rotation * points));
    checkFrame(plane);
  }
}

TEST_CASE("both plane fit overloads agree", "[plane_fit]")
{
  const TiltedSample s = tiltedPlane(500, 0.05, 17);
  const crass::Plane from_points = crass::fitPlane(s.points);

  // Accumulate the centroid and population covariance the way a filter would.
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sum_outer = Eigen::Matrix3d::Zero();
  for (int k = 0; k < s.points.cols(); ++k) {
    sum += s.points.col(k);
    sum_outer += s.points.col(k) * s.points.col(k).transpose();
  }
  const double n = double(s.points.cols());
  const Eigen::Vector3d centroid = sum / n;
  const Eigen::Matrix3d covariance = sum_outer / n - centroid * centroid.transpose();
  const crass::Plane from_moments = crass::fitPlane(centroid, covariance);

  CHECK(from_moments.centroid.isApprox(from_points.centroid, 1e-12));
  CHECK(from_moments.variances.isApprox(from_points.variances, 1e-6));
  for (int c = 0; c < 3; ++c) {
    INFO("axis " << c);
    CHECK(lineAngle(from_moments.axes.col(c), from_points.axes.col(c)) < 1e-6);
  }
  checkFrame(from_moments);
}

TEST_CASE("plane fit of degenerate inputs still gives a unit normal", "[plane_fit]")
{
  SECTION("collinear points")
  {
    const Eigen::Vector3d dir = Eigen::Vector3d(1.0, -2.0, 0.5).normalized();
    Eigen::Matrix3Xd points(3, 10);
    for (int k = 0; k < 10; ++k)
      points.col(k) = Eigen::Vector3d(1.0, 1.0, 1.0) + (k - 4.5) * dir;
    const crass::Plane plane = crass::fitPlane(points);
    CHECK(plane.normal().norm() == Approx(1.0));
    CHECK(std::abs(plane.normal().dot(dir)) < 1e-9);
    CHECK(lineAngle(plane.axes.col(0), dir) < 1e-9);
    checkFrame(plane);
  }

  SECTION("a single point")
  {
    Eigen::Matrix3Xd points(3, 1);
    points << 1.0, 2.0, 3.0;
    const crass::Plane plane = crass::fitPlane(points);
    CHECK(plane.centroid == Eigen::Vector3d(1.0, 2.0, 3.0));
    CHECK(plane.normal().norm() == Approx(1.0));
    CHECK(plane.variances.cwiseAbs().maxCoeff() == 0.0);
    checkFrame(plane);
  }

  SECTION("two points")
  {
    Eigen::Matrix3Xd points(3, 2);
    points << 0.0, 2.0, //
        0.0, 0.0,       //
        0.0, 2.0;
    const crass::Plane plane = crass::fitPlane(points);
    CHECK(plane.centroid.isApprox(Eigen::Vector3d(1.0, 0.0, 1.0)));
    CHECK(plane.variances(0) == Approx(2.0)); // squared half distance: 2
    CHECK(std::abs(plane.normal().dot(Eigen::Vector3d(1.0, 0.0, 1.0).normalized())) < 1e-12);
    checkFrame(plane);
  }
}
