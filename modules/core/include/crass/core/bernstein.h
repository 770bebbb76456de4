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

/// The values of the degree + 1 Bernstein polynomials of one degree: a vector of at
/// most kMaxBezierDegree + 1 entries that lives on the stack (the fit and the sampling
/// evaluate millions of them).
using BernsteinValues = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxBezierDegree + 1, 1>;

/// All degree+1 Bernstein polynomials of `degree` at t (values(i) = B_i^n(t)).
/// Degree in [0, kMaxBezierDegree]. They sum to one for every t.
BernsteinValues
bernsteinBasis(int degree, double t);

/// Derivatives d/dt B_i^n(t) for i = 0..degree, degree in [0, kMaxBezierDegree].
BernsteinValues
bernsteinBasisDerivative(int degree, double t);

/// The degree elevation from `from` to `to` (0 <= from <= to): the (from + 1) x
/// (to + 1) matrix E with B_i^from(t) = sum_j E(i, j) B_j^to(t) for every t, so a
/// curve with control points c of degree `from` has control points E^T c of degree
/// `to` (Farin, "Curves and Surfaces for CAGD", degree elevation repeated):
/// E(i, j) = C(from, i) C(to - from, j - i) / C(to, j).
Eigen::MatrixXd
degreeElevation(int from, int to);

} // namespace crass
