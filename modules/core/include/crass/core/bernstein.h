#pragma once

#include <Eigen/Core>

namespace crass {

/// Largest Bezier degree crass supports in each parameter direction.
constexpr int kMaxBezierDegree = 6;

/// Binomial coefficient C(n, k) as a double (0 when k < 0 or k > n).
double
binomial(int n, int k);

/// Bernstein polynomial B_i^n(t) = C(n, i) t^i (1 - t)^(n - i).
double
bernstein(int degree, int i, double t);

/// All degree+1 Bernstein polynomials of `degree` at t (values(i) = B_i^n(t)).
/// Degree in [0, kMaxBezierDegree]. They sum to one for every t.
Eigen::VectorXd
bernsteinBasis(int degree, double t);

/// Derivatives d/dt B_i^n(t) for i = 0..degree.
Eigen::VectorXd
bernsteinBasisDerivative(int degree, double t);

} // namespace crass
