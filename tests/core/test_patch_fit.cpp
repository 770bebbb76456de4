#include <crass/core/patch_fit.h>

#include <catch2/catch.hpp>

#include <algorithm>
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
  for (int c = 0; c < cp.cols(); ++c)
    cp.col(c) << 5.0 * d(rng), 5.0 * d(rng), 5.0 * d(rng);
  return cp;
}

// A regular grid of (u, v) in [0, 1]^2, nu x nv points.
Eigen::Matrix2Xd
uvGrid(int nu, int nv)
{
  Eigen::Matrix2Xd uv(2, nu * nv);
  for (int a = 0; a < nu; ++a)
    for (int b = 0; b < nv; ++b)
      uv.col(a * nv + b) << double(a) / (nu - 1), double(b) / (nv - 1);
  return uv;
}

Eigen::Matrix2Xd
uvRandom(int count, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(0.0, 1.0);
  Eigen::Matrix2Xd uv(2, count);
  for (int k = 0; k < count; ++k)
    uv.col(k) << d(rng), d(rng);
  return uv;
}

Eigen::Matrix3Xd
samples(const crass::BezierPatch& patch, const Eigen::Matrix2Xd& uv)
{
  Eigen::Matrix3Xd out(3, uv.cols());
  for (Eigen::Index k = 0; k < uv.cols(); ++k)
    out.col(k) = patch.positionLocal(uv(0, k), uv(1, k));
  return out;
}

// Largest distance between two patches' positions over a grid of (u, v).
double
maxDistance(const crass::BezierPatch& a, const crass::BezierPatch& b)
{
  double worst = 0.0;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j)
      worst = std::max(worst, (a.positionLocal(i / 20.0, j / 20.0) - b.positionLocal(i / 20.0, j / 20.0)).norm());
  return worst;
}

} // namespace

TEST_CASE("patch fit reproduces a known bicubic patch", "[patch_fit]")
{
  const crass::BezierPatch truth(3, 3, randomControlPoints(3, 3, 21));

  SECTION("from a regular grid")
  {
    const Eigen::Matrix2Xd uv = uvGrid(8, 9);
    const Eigen::VectorXd weights = Eigen::VectorXd::Ones(uv.cols());
    const crass::PatchFitResult fit = crass::fitBezierPatch(3, 3, uv, samples(truth, uv), weights);
    REQUIRE(fit.ok);
    CHECK(fit.error.empty());
    CHECK(fit.patch.degreeU() == 3);
    CHECK(fit.patch.degreeV() == 3);
    CHECK((fit.patch.controlPoints() - truth.controlPoints()).cwiseAbs().maxCoeff() < 1e-9);
    CHECK(maxDistance(fit.patch, truth) < 1e-9);
    CHECK(fit.rms_residual < 1e-10);
  }

  SECTION("from random parameters and random positive weights")
  {
    const Eigen::Matrix2Xd uv = uvRandom(200, 4);
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> w(0.1, 10.0);
    Eigen::VectorXd weights(uv.cols());
    for (Eigen::Index k = 0; k < weights.size(); ++k)
      weights(k) = w(rng);
    const crass::PatchFitResult fit = crass::fitBezierPatch(3, 3, uv, samples(truth, uv), weights);
    REQUIRE(fit.ok);
    CHECK((fit.patch.controlPoints() - truth.controlPoints()).cwiseAbs().maxCoeff() < 1e-9);
    CHECK(fit.rms_residual < 1e-10);
  }

  SECTION("exactly as many points as control points")
  {
    const Eigen::Matrix2Xd uv = uvGrid(4, 4);
    const crass::PatchFitResult fit = crass::fitBezierPatch(3, 3, uv, samples(truth, uv), Eigen::VectorXd::Ones(16));
    REQUIRE(fit.ok);
    CHECK((fit.patch.controlPoints() - truth.controlPoints()).cwiseAbs().maxCoeff() < 1e-9);
  }
}

TEST_CASE("patch fit keeps the control point order for unequal degrees", "[patch_fit]")
{
  for (auto [n, m] : {std::pair<int, int>{2, 4}, {4, 2}, {1, 3}, {5, 1}, {6, 6}}) {
    INFO("degrees " << n << ", " << m);
    const crass::BezierPatch truth(n, m, randomControlPoints(n, m, unsigned(n * 10 + m)));
    const Eigen::Matrix2Xd uv = uvGrid(n + 4, m + 4);
    const crass::PatchFitResult fit = crass::fitBezierPatch(n, m, uv, samples(truth, uv),
                                                            Eigen::VectorXd::Ones(uv.cols()));
    REQUIRE(fit.ok);
    CHECK(fit.patch.degreeU() == n);
    CHECK(fit.patch.degreeV() == m);
    CHECK((fit.patch.controlPoints() - truth.controlPoints()).cwiseAbs().maxCoeff() < 1e-8);
    CHECK(maxDistance(fit.patch, truth) < 1e-8);
  }
}

TEST_CASE("patch fit stores the frame without using it", "[patch_fit]")
{
  const crass::BezierPatch truth(2, 2, randomControlPoints(2, 2, 5));
  const Eigen::Matrix2Xd uv = uvGrid(5, 5);
  crass::LocalFrame frame;
  frame.origin = Eigen::Vector3d(1.0, 2.0, 3.0);
  frame.axes << 0.0, -1.0, 0.0, //
      1.0, 0.0, 0.0,            //
      0.0, 0.0, 1.0;
  const crass::PatchFitResult fit = crass::fitBezierPatch(2, 2, uv, samples(truth, uv), Eigen::VectorXd::Ones(25),
                                                          frame);
  REQUIRE(fit.ok);
  CHECK(fit.patch.frame().origin == frame.origin);
  CHECK(fit.patch.frame().axes == frame.axes);
  CHECK((fit.patch.controlPoints() - truth.controlPoints()).cwiseAbs().maxCoeff() < 1e-9);
}

TEST_CASE("patch fit rejects under-determined systems", "[patch_fit]")
{
  const crass::BezierPatch truth(3, 3, randomControlPoints(3, 3, 6));

  SECTION("fewer points than control points")
  {
    const Eigen::Matrix2Xd uv = uvRandom(15, 1);
    const crass::PatchFitResult fit = crass::fitBezierPatch(3, 3, uv, samples(truth, uv), Eigen::VectorXd::Ones(15));
    CHECK_FALSE(fit.ok);
    CHECK_FALSE(fit.error.empty());
  }

  SECTION("no points at all")
  {
    const crass::PatchFitResult fit = crass::fitBezierPatch(3, 3, Eigen::Matrix2Xd(2, 0), Eigen::Matrix3Xd(3, 0),
                                                            Eigen::VectorXd(0));
    CHECK_FALSE(fit.ok);
    CHECK_FALSE(fit.error.empty());
  }

  SECTION("all points on one line in uv")
  {
    // Many points, but on the diagonal u = v the 16 products B_i(t) B_j(t) span only
    // the polynomials of degree 6 in t: rank 7.
    Eigen::Matrix2Xd uv(2, 100);
    for (int k = 0; k < 100; ++k)
      uv.col(k) << k / 99.0, k / 99.0;
    const crass::PatchFitResult fit = crass::fitBezierPatch(3, 3, uv, samples(truth, uv), Eigen::VectorXd::Ones(100));
    CHECK_FALSE(fit.ok);
    CHECK_FALSE(fit.error.empty());
  }

  SECTION("all points on a line of constant u")
  {
    Eigen::Matrix2Xd uv(2, 50);
    for (int k = 0; k < 50; ++k)
      uv.col(k) << 0.3, k / 49.0;
    const crass::PatchFitResult fit = crass::fitBezierPatch(3, 3, uv, samples(truth, uv), Eigen::VectorXd::Ones(50));
    CHECK_FALSE(fit.ok);
    CHECK_FALSE(fit.error.empty());
  }

  SECTION("enough points but only three distinct u values")
  {
    // A 3 x 20 grid: cubic in u needs four distinct u.
    const Eigen::Matrix2Xd uv = uvGrid(3, 20);
    const crass::PatchFitResult fit = crass::fitBezierPatch(3, 3, uv, samples(truth, uv),
                                                            Eigen::VectorXd::Ones(uv.cols()));
    CHECK_FALSE(fit.ok);
    CHECK_FALSE(fit.error.empty());
  }

  SECTION("degrees out of range")
  {
    const Eigen::Matrix2Xd uv = uvGrid(10, 10);
    const Eigen::Matrix3Xd t = samples(truth, uv);
    const Eigen::VectorXd w = Eigen::VectorXd::Ones(uv.cols());
    for (auto [n, m] : {std::pair<int, int>{0, 3}, {3, 0}, {7, 3}, {3, 7}, {-1, 2}}) {
      INFO("degrees " << n << ", " << m);
      const crass::PatchFitResult fit = crass::fitBezierPatch(n, m, uv, t, w);
      CHECK_FALSE(fit.ok);
      CHECK_FALSE(fit.error.empty());
    }
  }

  SECTION("sizes that differ")
  {
    const Eigen::Matrix2Xd uv = uvGrid(6, 6);
    const Eigen::Matrix3Xd t = samples(truth, uv);
    const crass::PatchFitResult fewer_weights = crass::fitBezierPatch(3, 3, uv, t,
                                                                      Eigen::VectorXd::Ones(uv.cols() - 1));
    CHECK_FALSE(fewer_weights.ok);
    CHECK_FALSE(fewer_weights.error.empty());
    const crass::PatchFitResult fewer_targets = crass::fitBezierPatch(3, 3, uv, t.leftCols(t.cols() - 1),
                                                                      Eigen::VectorXd::Ones(uv.cols()));
    CHECK_FALSE(fewer_targets.ok);
    CHECK_FALSE(fewer_targets.error.empty());
  }
}

TEST_CASE("patch fit weights decide between inconsistent targets", "[patch_fit]")
{
  // Two target sets at the same parameters, from two different patches. The weighted
  // least-squares solution is their weighted mean, control point by control point.
  const crass::BezierPatch a(3, 3, randomControlPoints(3, 3, 31));
  const crass::BezierPatch b(3, 3, randomControlPoints(3, 3, 32));
  const Eigen::Matrix2Xd grid = uvGrid(7, 7);
  const Eigen::Index k = grid.cols();
  Eigen::Matrix2Xd uv(2, 2 * k);
  uv << grid, grid;
  Eigen::Matrix3Xd targets(3, 2 * k);
  targets << samples(a, grid), samples(b, grid);

  const double heavy = 100.0, light = 1.0;
  Eigen::VectorXd weights(2 * k);
  weights << Eigen::VectorXd::Constant(k, heavy), Eigen::VectorXd::Constant(k, light);

  const crass::PatchFitResult fit = crass::fitBezierPatch(3, 3, uv, targets, weights);
  REQUIRE(fit.ok);
  const Eigen::Matrix3Xd expected = (heavy * a.controlPoints() + light * b.controlPoints()) / (heavy + light);
  CHECK((fit.patch.controlPoints() - expected).cwiseAbs().maxCoeff() < 1e-9);
  CHECK(maxDistance(fit.patch, a) < maxDistance(fit.patch, b) / 50.0);

  SECTION("swapping the weights swaps the winner")
  {
    Eigen::VectorXd swapped(2 * k);
    swapped << Eigen::VectorXd::Constant(k, light), Eigen::VectorXd::Constant(k, heavy);
    const crass::PatchFitResult other = crass::fitBezierPatch(3, 3, uv, targets, swapped);
    REQUIRE(other.ok);
    CHECK(maxDistance(other.patch, b) < maxDistance(other.patch, a) / 50.0);
  }

  SECTION("scaling all weights changes nothing")
  {
    const crass::PatchFitResult scaled = crass::fitBezierPatch(3, 3, uv, targets, Eigen::VectorXd(weights * 1e3));
    REQUIRE(scaled.ok);
    CHECK((scaled.patch.controlPoints() - fit.patch.controlPoints()).cwiseAbs().maxCoeff() < 1e-9);
  }
}

TEST_CASE("patch fit residual", "[patch_fit]")
{
  const crass::BezierPatch truth(3, 3, randomControlPoints(3, 3, 41));
  const Eigen::Matrix2Xd grid = uvGrid(7, 6);
  const Eigen::Index k = grid.cols();
  const Eigen::Matrix3Xd exact = samples(truth, grid);

  SECTION("exact data has no residual")
  {
    const crass::PatchFitResult fit = crass::fitBezierPatch(3, 3, grid, exact, Eigen::VectorXd::Ones(k));
    REQUIRE(fit.ok);
    CHECK(fit.rms_residual < 1e-10);
  }

  SECTION("a constant offset of all targets moves the control points, not the residual")
  {
    // The basis sums to one, so every control point moves by the offset.
    const Eigen::Vector3d offset(0.5, -2.0, 3.0);
    const crass::PatchFitResult fit = crass::fitBezierPatch(3, 3, grid, Eigen::Matrix3Xd(exact.colwise() + offset),
                                                            Eigen::VectorXd::Ones(k));
    REQUIRE(fit.ok);
    CHECK(((fit.patch.controlPoints().colwise() - offset) - truth.controlPoints()).cwiseAbs().maxCoeff() < 1e-9);
    CHECK(fit.rms_residual < 1e-10);
  }

  SECTION("targets offset by +d and -d along a direction: residual d")
  {
    // Each parameter carries two targets, f + d e and f - d e. With equal weights the fit
    // is f, and every target is d away from it.
    const double d = 0.25;
    const Eigen::Vector3d e = Eigen::Vector3d(1.0, 2.0, 2.0) / 3.0;
    Eigen::Matrix2Xd uv(2, 2 * k);
    uv << grid, grid;
    Eigen::Matrix3Xd targets(3, 2 * k);
    targets << (exact.colwise() + d * e), (exact.colwise() - d * e);
    const crass::PatchFitResult fit = crass::fitBezierPatch(3, 3, uv, targets, Eigen::VectorXd::Ones(2 * k));
    REQUIRE(fit.ok);
    CHECK(maxDistance(fit.patch, truth) < 1e-9);
    CHECK(fit.rms_residual == Approx(d).epsilon(1e-9));
  }

  SECTION("unequal weights: residual is unweighted")
  {
    // Weights w1, w2 on the +d and -d targets put the fit at f + c e with
    // c = d (w1 - w2) / (w1 + w2); residuals d - c and d + c, so the unweighted RMS is
    // sqrt(d^2 + c^2).
    const double d = 0.4, w1 = 3.0, w2 = 1.0;
    const double c = d * (w1 - w2) / (w1 + w2);
    const Eigen::Vector3d e = Eigen::Vector3d::UnitZ();
    Eigen::Matrix2Xd uv(2, 2 * k);
    uv << grid, grid;
    Eigen::Matrix3Xd targets(3, 2 * k);
    targets << (exact.colwise() + d * e), (exact.colwise() - d * e);
    Eigen::VectorXd weights(2 * k);
    weights << Eigen::VectorXd::Constant(k, w1), Eigen::VectorXd::Constant(k, w2);
    const crass::PatchFitResult fit = crass::fitBezierPatch(3, 3, uv, targets, weights);
    REQUIRE(fit.ok);
    CHECK(((fit.patch.controlPoints().colwise() - c * e) - truth.controlPoints()).cwiseAbs().maxCoeff() < 1e-9);
    CHECK(fit.rms_residual == Approx(std::sqrt(d * d + c * c)).epsilon(1e-9));
  }

  SECTION("a bilinear fit of noisy bicubic data: residual is the RMS of the returned patch")
  {
    // A bilinear patch fitted to noisy data: rms_residual must equal the RMS computed
    // from the returned patch.
    std::mt19937 rng(2);
    std::normal_distribution<double> noise(0.0, 0.1);
    Eigen::Matrix3Xd noisy = exact;
    for (Eigen::Index c = 0; c < k; ++c)
      noisy.col(c) += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    const crass::PatchFitResult fit = crass::fitBezierPatch(1, 1, grid, noisy, Eigen::VectorXd::Ones(k));
    REQUIRE(fit.ok);
    double sum = 0.0;
    for (Eigen::Index c = 0; c < k; ++c)
      sum += (fit.patch.positionLocal(grid(0, c), grid(1, c)) - noisy.col(c)).squaredNorm();
    CHECK(fit.rms_residual == Approx(std::sqrt(sum / double(k))).epsilon(1e-12));
    CHECK(fit.rms_residual > 0.05);
  }
}
