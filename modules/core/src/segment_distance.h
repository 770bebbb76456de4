#pragma once

// Internal to crass::core: the distance from a point to a segment, in 2D or 3D.

#include <Eigen/Core>

#include <algorithm>

namespace crass::detail {

template <typename Vector>
double
segmentDistance(const Vector& p, const Vector& a, const Vector& b)
{
  const Vector ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

} // namespace crass::detail
