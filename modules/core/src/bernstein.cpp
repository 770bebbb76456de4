#include <crass/core/bernstein.h>

#include <cassert>
#include <cmath>

namespace crass {

double
binomial(int n, int k)
{
  if (k < 0 || k > n)
    return 0.0;
  double c = 1.0;
  for (int j = 1; j <= k; ++j)
    c = c * double(n - k + j) / double(j);
  return c;
}

double
bernstein(int degree, int i, double t)
{
  if (i < 0 || i > degree)
    return 0.0;
  return binomial(degree, i) * std::pow(t, i) * std::pow(1.0 - t, degree - i);
}

Eigen::VectorXd
bernsteinBasis(int degree, double t)
{
  assert(degree >= 0 && degree <= kMaxBezierDegree);
  Eigen::VectorXd b(degree + 1);
  // Powers built up once, so each value costs two multiplications.
  double t_pow[kMaxBezierDegree + 1];
  double s_pow[kMaxBezierDegree + 1];
  t_pow[0] = s_pow[0] = 1.0;
  for (int k = 1; k <= degree; ++k) {
    t_pow[k] = t_pow[k - 1] * t;
    s_pow[k] = s_pow[k - 1] * (1.0 - t);
  }
  for (int i = 0; i <= degree; ++i)
    b(i) = binomial(degree, i) * t_pow[i] * s_pow[degree - i];
  return b;
}

Eigen::VectorXd
bernsteinBasisDerivative(int degree, double t)
{
  Eigen::VectorXd d = Eigen::VectorXd::Zero(degree + 1);
  if (degree == 0)
    return d;
  // d/dt B_i^n = n (B_{i-1}^{n-1} - B_i^{n-1}).
  const Eigen::VectorXd lower = bernsteinBasis(degree - 1, t);
  for (int i = 0; i <= degree; ++i) {
    const double left = i > 0 ? lower(i - 1) : 0.0;
    const double right = i < degree ? lower(i) : 0.0;
    d(i) = degree * (left - right);
  }
  return d;
}

} // namespace crass
