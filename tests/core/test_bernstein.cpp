#include <crass/core/bernstein.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

namespace {

// Many t in [0, 1], both ends included, plus a few irregular values.
std::vector<double>
sampleTs()
{
  std::vector<double> ts;
  for (int k = 0; k <= 40; ++k)
    ts.push_back(k / 40.0);
  for (double t : {1e-9, 0.123456789, 0.3333333333, 0.70710678, 1.0 - 1e-9})
    ts.push_back(t);
  return ts;
}

} // namespace

TEST_CASE("binomial coefficients", "[bernstein]")
{
  CHECK(crass::binomial(0, 0) == 1.0);
  CHECK(crass::binomial(1, 0) == 1.0);
  CHECK(crass::binomial(1, 1) == 1.0);
  CHECK(crass::binomial(4, 2) == 6.0);
  CHECK(crass::binomial(5, 2) == 10.0);
  CHECK(crass::binomial(6, 3) == 20.0);
  CHECK(crass::binomial(6, 1) == 6.0);
  CHECK(crass::binomial(10, 5) == 252.0);

  SECTION("out of range is zero")
  {
    CHECK(crass::binomial(3, -1) == 0.0);
    CHECK(crass::binomial(3, 4) == 0.0);
    CHECK(crass::binomial(0, 1) == 0.0);
  }

  SECTION("symmetry, Pascal's rule and row sums")
  {
    for (int n = 0; n <= 12; ++n) {
      double row_sum = 0.0;
      for (int k = 0; k <= n; ++k) {
        INFO("n = " << n << ", k = " << k);
        CHECK(crass::binomial(n, k) == crass::binomial(n, n - k));
        if (n > 0)
          CHECK(crass::binomial(n, k) == crass::binomial(n - 1, k - 1) + crass::binomial(n - 1, k));
        row_sum += crass::binomial(n, k);
      }
      CHECK(row_sum == std::ldexp(1.0, n));
    }
  }
}

TEST_CASE("Bernstein basis is a partition of unity", "[bernstein]")
{
  for (int degree = 0; degree <= crass::kMaxBezierDegree; ++degree)
    for (double t : sampleTs()) {
      INFO("degree = " << degree << ", t = " << t);
      const Eigen::VectorXd b = crass::bernsteinBasis(degree, t);
      REQUIRE(b.size() == degree + 1);
      CHECK(b.sum() == Approx(1.0).margin(1e-14));
    }
}

TEST_CASE("Bernstein basis is non-negative on the unit interval", "[bernstein]")
{
  for (int degree = 0; degree <= crass::kMaxBezierDegree; ++degree)
    for (double t : sampleTs()) {
      INFO("degree = " << degree << ", t = " << t);
      const Eigen::VectorXd b = crass::bernsteinBasis(degree, t);
      CHECK(b.minCoeff() >= 0.0);
      CHECK(b.maxCoeff() <= 1.0);
      for (int i = 0; i <= degree; ++i)
        CHECK(crass::bernstein(degree, i, t) >= 0.0);
    }
}

TEST_CASE("Bernstein basis endpoint values", "[bernstein]")
{
  for (int degree = 0; degree <= crass::kMaxBezierDegree; ++degree) {
    INFO("degree = " << degree);
    const Eigen::VectorXd b0 = crass::bernsteinBasis(degree, 0.0);
    const Eigen::VectorXd b1 = crass::bernsteinBasis(degree, 1.0);
    for (int i = 0; i <= degree; ++i) {
      INFO("i = " << i);
      CHECK(b0(i) == (i == 0 ? 1.0 : 0.0));
      CHECK(b1(i) == (i == degree ? 1.0 : 0.0));
    }
  }
}

TEST_CASE("bernstein() agrees with the closed form and with bernsteinBasis()", "[bernstein]")
{
  for (int degree = 0; degree <= crass::kMaxBezierDegree; ++degree)
    for (double t : sampleTs()) {
      const Eigen::VectorXd b = crass::bernsteinBasis(degree, t);
      for (int i = 0; i <= degree; ++i) {
        INFO("degree = " << degree << ", i = " << i << ", t = " << t);
        const double expected = crass::binomial(degree, i) * std::pow(t, i) * std::pow(1.0 - t, degree - i);
        CHECK(crass::bernstein(degree, i, t) == Approx(expected).margin(1e-15));
        CHECK(b(i) == Approx(expected).margin(1e-15));
      }
      CHECK(crass::bernstein(degree, -1, t) == 0.0);
      CHECK(crass::bernstein(degree, degree + 1, t) == 0.0);
    }

  SECTION("a few values by hand")
  {
    // B_1^2(1/2) = 2 * 1/2 * 1/2, B_1^3(1/4) = 3 * 1/4 * 9/16.
    CHECK(crass::bernstein(2, 1, 0.5) == Approx(0.5));
    CHECK(crass::bernstein(3, 1, 0.25) == Approx(27.0 / 64.0));
    CHECK(crass::bernstein(6, 3, 0.5) == Approx(20.0 / 64.0));
  }
}

TEST_CASE("Bernstein derivative matches a central finite difference", "[bernstein]")
{
  const double h = 1e-6;
  for (int degree = 0; degree <= crass::kMaxBezierDegree; ++degree)
    for (int k = 1; k < 40; ++k) {
      const double t = k / 40.0;
      INFO("degree = " << degree << ", t = " << t);
      const Eigen::VectorXd d = crass::bernsteinBasisDerivative(degree, t);
      REQUIRE(d.size() == degree + 1);
      const Eigen::VectorXd fd = (crass::bernsteinBasis(degree, t + h) - crass::bernsteinBasis(degree, t - h)) /
                                 (2.0 * h);
      CHECK((d - fd).cwiseAbs().maxCoeff() < 1e-7);
      // The basis sums to one, so the derivatives sum to zero.
      CHECK(std::abs(d.sum()) < 1e-12);
    }

  SECTION("endpoint derivatives")
  {
    // At t = 0 only B_0 and B_1 have a non-zero slope: -n and +n.
    for (int degree = 1; degree <= crass::kMaxBezierDegree; ++degree) {
      INFO("degree = " << degree);
      const Eigen::VectorXd d0 = crass::bernsteinBasisDerivative(degree, 0.0);
      const Eigen::VectorXd d1 = crass::bernsteinBasisDerivative(degree, 1.0);
      CHECK(d0(0) == Approx(-degree));
      CHECK(d0(1) == Approx(degree));
      CHECK(d1(degree) == Approx(degree));
      CHECK(d1(degree - 1) == Approx(-degree));
      for (int i = 2; i <= degree; ++i)
        CHECK(d0(i) == Approx(0.0).margin(1e-15));
      for (int i = 0; i + 2 <= degree; ++i)
        CHECK(d1(i) == Approx(0.0).margin(1e-15));
    }
    CHECK(crass::bernsteinBasisDerivative(0, 0.3).cwiseAbs().maxCoeff() == 0.0);
  }
}

TEST_CASE("degree elevation writes each basis in a higher degree's basis", "[bernstein]")
{
  for (int from = 0; from <= crass::kMaxBezierDegree; ++from)
    for (int to = from; to <= crass::kMaxBezierDegree; ++to) {
      const Eigen::MatrixXd e = crass::degreeElevation(from, to);
      REQUIRE(e.rows() == from + 1);
      REQUIRE(e.cols() == to + 1);
      // Both bases sum to one, so each column of E sums to one.
      CHECK((e.colwise().sum().array() - 1.0).abs().maxCoeff() < 1e-12);
      for (int k = 0; k <= 20; ++k) {
        const double t = k / 20.0;
        INFO("from " << from << " to " << to << ", t = " << t);
        const Eigen::VectorXd low = crass::bernsteinBasis(from, t);
        const Eigen::VectorXd high = crass::bernsteinBasis(to, t);
        CHECK((low - e * high).cwiseAbs().maxCoeff() < 1e-13);
        // The derivatives follow, so slope rows elevate with the same matrix.
        const Eigen::VectorXd dlow = crass::bernsteinBasisDerivative(from, t);
        const Eigen::VectorXd dhigh = crass::bernsteinBasisDerivative(to, t);
        CHECK((dlow - e * dhigh).cwiseAbs().maxCoeff() < 1e-12);
      }
    }
  // Degree 1 to 2: B_0^1 = B_0^2 + B_1^2 / 2.
  const Eigen::MatrixXd e = crass::degreeElevation(1, 2);
  CHECK(e(0, 0) == Approx(1.0));
  CHECK(e(0, 1) == Approx(0.5));
  CHECK(e(0, 2) == Approx(0.0).margin(1e-15));
}
