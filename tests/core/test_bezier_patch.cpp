#include <crass/core/bernstein.h>
#include <crass/core/bezier_patch.h>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <utility>

namespace {

Eigen::Matrix3Xd
randomControlPoints(int degree_u, int degree_v, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  Eigen::Matrix3Xd cp(3, (degree_u + 1) * (degree_v + 1));
  for (int i = 0; i <= degree_u; ++i)
    for (int j = 0; j <= degree_v; ++j)
      cp.col(i * (degree_v + 1) + j) << double(i) + 0.3 * d(rng), double(j) + 0.3 * d(rng), d(rng);
  return cp;
}

crass::LocalFrame
someFrame()
{
  crass::LocalFrame frame;
  frame.origin = Eigen::Vector3d(10.0, -3.0, 2.5);
  frame.axes = (Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -1.0, 0.8).normalized())).toRotationMatrix();
  return frame;
}

// Direct double sum of the definition, independent of the class.
Eigen::Vector3d
definition(int n, int m, const Eigen::Matrix3Xd& cp, double u, double v)
{
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= m; ++j)
      p += crass::bernstein(n, i, u) * crass::bernstein(m, j, v) * cp.col(i * (m + 1) + j);
  return p;
}

} // namespace

TEST_CASE("BezierPatch stores what it is given", "[bezier_patch]")
{
  const Eigen::Matrix3Xd cp = randomControlPoints(2, 3, 1);
  const crass::LocalFrame frame = someFrame();
  const crass::BezierPatch patch(2, 3, cp, frame);
  CHECK(patch.degreeU() == 2);
  CHECK(patch.degreeV() == 3);
  CHECK(patch.controlPoints() == cp);
  CHECK(patch.frame().origin == frame.origin);
  CHECK(patch.frame().axes == frame.axes);
  for (int i = 0; i <= 2; ++i)
    for (int j = 0; j <= 3; ++j)
      CHECK(patch.controlPoint(i, j) == cp.col(i * 4 + j));
}

TEST_CASE("BezierPatch corners are the corner control points", "[bezier_patch]")
{
  for (int n = 1; n <= crass::kMaxBezierDegree; ++n)
    for (int m = 1; m <= crass::kMaxBezierDegree; ++m) {
      INFO("degrees " << n << ", " << m);
      const crass::BezierPatch patch(n, m, randomControlPoints(n, m, unsigned(10 * n + m)));
      CHECK(patch.positionLocal(0.0, 0.0).isApprox(patch.controlPoint(0, 0), 1e-14));
      CHECK(patch.positionLocal(1.0, 0.0).isApprox(patch.controlPoint(n, 0), 1e-14));
      CHECK(patch.positionLocal(0.0, 1.0).isApprox(patch.controlPoint(0, m), 1e-14));
      CHECK(patch.positionLocal(1.0, 1.0).isApprox(patch.controlPoint(n, m), 1e-14));
      CHECK(patch.evaluateLocal(1.0, 0.0).position.isApprox(patch.controlPoint(n, 0), 1e-14));
      CHECK(patch.evaluateLocal(0.0, 1.0).position.isApprox(patch.controlPoint(0, m), 1e-14));
      // The corner tangents are the control polygon's edges times the degree.
      const crass::PatchPoint c = patch.evaluateLocal(0.0, 0.0);
      CHECK(c.du.isApprox(n * (patch.controlPoint(1, 0) - patch.controlPoint(0, 0)), 1e-12));
      CHECK(c.dv.isApprox(m * (patch.controlPoint(0, 1) - patch.controlPoint(0, 0)), 1e-12));
    }
}

TEST_CASE("BezierPatch matches the tensor-product definition", "[bezier_patch]")
{
  const int n = 3, m = 2;
  const Eigen::Matrix3Xd cp = randomControlPoints(n, m, 2);
  const crass::BezierPatch patch(n, m, cp);
  for (double u : {0.0, 0.1, 0.37, 0.5, 0.81, 1.0})
    for (double v : {0.0, 0.23, 0.5, 0.66, 1.0}) {
      INFO("u = " << u << ", v = " << v);
      const Eigen::Vector3d expected = definition(n, m, cp, u, v);
      CHECK((patch.positionLocal(u, v) - expected).norm() < 1e-13);
      CHECK((patch.evaluateLocal(u, v).position - expected).norm() < 1e-13);
    }
}

TEST_CASE("BezierPatch with a planar control grid is the plane", "[bezier_patch]")
{
  // p_ij = o + (i / N) a + (j / M) b reproduces f(u, v) = o + u a + v b exactly
  // (linear precision), so du = a, dv = b and the normal is a x b normalised.
  const int n = 2, m = 3;
  const Eigen::Vector3d o(1.0, 2.0, -1.0), a(4.0, 1.0, 0.5), b(-1.0, 3.0, 2.0);
  Eigen::Matrix3Xd cp(3, (n + 1) * (m + 1));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= m; ++j)
      cp.col(i * (m + 1) + j) = o + (double(i) / n) * a + (double(j) / m) * b;
  const crass::BezierPatch patch(n, m, cp);
  const Eigen::Vector3d normal = a.cross(b).normalized();
  for (double u : {0.0, 0.2, 0.5, 0.9, 1.0})
    for (double v : {0.0, 0.3, 0.5, 0.75, 1.0}) {
      INFO("u = " << u << ", v = " << v);
      const crass::PatchPoint p = patch.evaluateLocal(u, v);
      CHECK((p.position - (o + u * a + v * b)).norm() < 1e-13);
      CHECK((p.du - a).norm() < 1e-12);
      CHECK((p.dv - b).norm() < 1e-12);
      CHECK((p.normal - normal).norm() < 1e-12);
    }

  SECTION("a bilinear patch of a flat square has normal +z")
  {
    Eigen::Matrix3Xd square(3, 4);
    // p00, p01, p10, p11: u along x, v along y.
    square << 0.0, 0.0, 2.0, 2.0, //
        0.0, 2.0, 0.0, 2.0,       //
        5.0, 5.0, 5.0, 5.0;
    const crass::BezierPatch flat(1, 1, square);
    const crass::PatchPoint p = flat.evaluateLocal(0.25, 0.75);
    CHECK(p.position.isApprox(Eigen::Vector3d(0.5, 1.5, 5.0)));
    CHECK(p.normal.isApprox(Eigen::Vector3d::UnitZ()));
  }
}

TEST_CASE("BezierPatch world evaluation under a rotated, translated frame", "[bezier_patch]")
{
  const int n = 3, m = 3;
  const crass::LocalFrame frame = someFrame();
  REQUIRE(frame.axes.determinant() == Approx(1.0));
  const crass::BezierPatch patch(n, m, randomControlPoints(n, m, 3), frame);
  const crass::BezierPatch untransformed(n, m, patch.controlPoints());

  for (double u : {0.0, 0.25, 0.6, 1.0})
    for (double v : {0.0, 0.4, 0.8, 1.0}) {
      INFO("u = " << u << ", v = " << v);
      const crass::PatchPoint local = patch.evaluateLocal(u, v);
      const crass::PatchPoint world = patch.evaluate(u, v);
      const crass::PatchPoint identity = untransformed.evaluate(u, v);
      CHECK((world.position - (frame.origin + frame.axes * local.position)).norm() < 1e-12);
      CHECK((world.du - frame.axes * local.du).norm() < 1e-12);
      CHECK((world.dv - frame.axes * local.dv).norm() < 1e-12);
      CHECK((world.normal - frame.axes * local.normal).norm() < 1e-12);
      // The world normal is still du x dv of the world derivatives.
      CHECK((world.normal - world.du.cross(world.dv).normalized()).norm() < 1e-12);
      CHECK(world.normal.norm() == Approx(1.0));
      // The local frame maps the world position back to the local one.
      CHECK((frame.toLocal(world.position) - local.position).norm() < 1e-12);
      // A default frame is the identity.
      CHECK((identity.position - local.position).norm() == 0.0);
      CHECK((identity.normal - local.normal).norm() == 0.0);
      CHECK((patch.positionLocal(u, v) - local.position).norm() < 1e-14);
    }
}

TEST_CASE("BezierPatch derivatives match finite differences", "[bezier_patch]")
{
  const double h = 1e-6;
  for (auto [n, m] : {std::pair<int, int>{1, 1}, {2, 3}, {3, 3}, {4, 2}, {6, 6}}) {
    const crass::BezierPatch patch(n, m, randomControlPoints(n, m, unsigned(n * 7 + m)), someFrame());
    for (double u : {0.05, 0.3, 0.5, 0.77, 0.95})
      for (double v : {0.1, 0.45, 0.6, 0.9}) {
        INFO("degrees " << n << ", " << m << ", u = " << u << ", v = " << v);
        const crass::PatchPoint p = patch.evaluateLocal(u, v);
        const Eigen::Vector3d fd_u = (patch.positionLocal(u + h, v) - patch.positionLocal(u - h, v)) / (2.0 * h);
        const Eigen::Vector3d fd_v = (patch.positionLocal(u, v + h) - patch.positionLocal(u, v - h)) / (2.0 * h);
        CHECK((p.du - fd_u).norm() < 1e-6);
        CHECK((p.dv - fd_v).norm() < 1e-6);
        CHECK(p.normal.norm() == Approx(1.0));
        CHECK(std::abs(p.normal.dot(p.du)) < 1e-12 * (1.0 + p.du.norm()));
        CHECK(std::abs(p.normal.dot(p.dv)) < 1e-12 * (1.0 + p.dv.norm()));
        // World derivatives against world finite differences.
        const crass::PatchPoint w = patch.evaluate(u, v);
        const Eigen::Vector3d fdw_u = (patch.evaluate(u + h, v).position - patch.evaluate(u - h, v).position) /
                                      (2.0 * h);
        CHECK((w.du - fdw_u).norm() < 1e-6);
      }
  }
}

TEST_CASE("BezierPatch degenerate patch has a zero normal", "[bezier_patch]")
{
  Eigen::Matrix3Xd cp(3, 9);
  cp.colwise() = Eigen::Vector3d(1.0, 2.0, 3.0);
  const crass::BezierPatch patch(2, 2, cp);
  const crass::PatchPoint p = patch.evaluateLocal(0.4, 0.6);
  CHECK(p.position.isApprox(Eigen::Vector3d(1.0, 2.0, 3.0)));
  CHECK(p.du.norm() < 1e-14);
  CHECK(p.normal.norm() == 0.0);

  SECTION("default-constructed patch")
  {
    const crass::BezierPatch empty;
    CHECK(empty.degreeU() == 0);
    CHECK(empty.degreeV() == 0);
    CHECK(empty.controlPoints().cols() == 1);
    CHECK(empty.positionLocal(0.5, 0.5).norm() == 0.0);
  }
}

TEST_CASE("LocalFrame and UvDomain round trips", "[bezier_patch]")
{
  const crass::LocalFrame frame = someFrame();
  const Eigen::Vector3d world(3.0, -4.0, 12.0);
  CHECK((frame.toWorld(frame.toLocal(world)) - world).norm() < 1e-12);
  CHECK((frame.toLocal(frame.origin)).norm() < 1e-12);
  // The local x axis maps to the first column of axes.
  CHECK((frame.toWorld(Eigen::Vector3d::UnitX()) - (frame.origin + frame.axes.col(0))).norm() < 1e-12);
  CHECK((frame.directionToWorld(Eigen::Vector3d::UnitZ()) - frame.axes.col(2)).norm() < 1e-15);
  // Distances are preserved.
  const Eigen::Vector3d other(-1.0, 0.5, 2.0);
  CHECK((frame.toLocal(world) - frame.toLocal(other)).norm() == Approx((world - other).norm()));

  crass::UvDomain domain;
  domain.min = Eigen::Vector2d(-2.0, 1.0);
  domain.max = Eigen::Vector2d(6.0, 3.0);
  CHECK(domain.toUv(domain.min).isApprox(Eigen::Vector2d(0.0, 0.0)));
  CHECK(domain.toUv(domain.max).isApprox(Eigen::Vector2d(1.0, 1.0)));
  CHECK(domain.toUv(Eigen::Vector2d(0.0, 2.5)).isApprox(Eigen::Vector2d(0.25, 0.75)));
  CHECK(domain.toXy(Eigen::Vector2d(0.5, 0.5)).isApprox(Eigen::Vector2d(2.0, 2.0)));
  const Eigen::Vector2d xy(1.3, 2.9);
  CHECK((domain.toXy(domain.toUv(xy)) - xy).norm() < 1e-14);
}
