#include <crass/core/bernstein.h>

#include <cassert>
#include <cmath>

namespace crass {

namespace {

double
binomialProduct(int n, int k)
{
  double c = 1.0;
  for (int j = 1; j <= k; ++j)
    c = c * double(n - k + j) / double(j);
  return c;
}

/// C(n, k) for n up to kMaxBezierDegree, computed once (the same values).
struct BinomialTable {
  double value[kMaxBezierDegree + 1][kMaxBezierDegree + 1] = {};

  BinomialTable()
  {
    for (int n = 0; n <= kMaxBezierDegree; ++n)
      for (int k = 0; k <= n; ++k)
        value[n][k] = binomialProduct(n, k);
  }
};

const BinomialTable kBinomials;

} // namespace

double
binomial(int n, int k)
{
  if (k < 0 || k > n)
    return 0.0;
  return n <= kMaxBezierDegree ? kBinomials.value[n][k] : binomialProduct(n, k);
}

double
bernstein(int degree, int i, double t)
{
  if (i < 0 || i > degree)
    return 0.0;
  return binomial(degree, i) * std::pow(t, i) * std::pow(1.0 - t, degree - i);
}

BernsteinValues
bernsteinBasis(int degree, double t)
{
  assert(degree >= 0 && degree <= kMaxBezierDegree);
  BernsteinValues b(degree + 1);
  // Powers built up once, so each value costs two multiplications.
  double t_pow[kMaxBezierDegree + 1];
  double s_pow[kMaxBezierDegree + 1];
  t_pow[0] = s_pow[0] = 1.0;
  for (int k = 1; k <= degree; ++k) {
    t_pow[k] = t_pow[k - 1] * t;
    s_pow[k] = s_pow[k - 1] * (1.0 - t);
  }
  for (int i = 0; i <= degree; ++i)
    b(i) = kBinomials.value[degree][i] * t_pow[i] * s_pow[degree - i];
  return b;
}

BernsteinValues
bernsteinBasisDerivative(int degree, double t)
{
  assert(degree >= 0 && degree <= kMaxBezierDegree);
  BernsteinValues d = BernsteinValues::Zero(degree + 1);
  if (degree == 0)
    return d;
  // d/dt B_i^n = n (B_{i-1}^{n-1} - B_i^{n-1}).
  const BernsteinValues lower = bernsteinBasis(degree - 1, t);
  for (int i = 0; i <= degree; ++i) {
    const double left = i > 0 ? lower(i - 1) : 0.0;
    const double right = i < degree ? lower(i) : 0.0;
    d(i) = degree * (left - right);
  }
  return d;
}

Eigen::MatrixXd
degreeElevation(int from, int to)
{
  assert(from >= 0 && from <= to);
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(from + 1, to + 1);
  for (int i = 0; i <= from; ++i)
    for (int j = i; j <= i + to - from; ++j)
      e(i, j) = binomial(from, i) * binomial(to - from, j - i) / binomial(to, j);
  return e;
}

} // namespace crass
