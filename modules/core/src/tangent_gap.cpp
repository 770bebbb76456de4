#include <crass/core/tangent_gap.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace crass {

namespace {
// In double: EIGEN_PI is a long double, and arithmetic with it runs on the x87 unit
// in the loop over every neighbour direction.
constexpr double kPi = EIGEN_PI;
constexpr double kHalfPi = 0.5 * kPi;
constexpr double kTwoPi = 2.0 * kPi;
constexpr std::size_t kMaxBuckets = 64; // directions per call without a sort

/// Polar angle of (x, y) in [0, 2 pi), not both zero, to within 2e-5 rad: a minimax
/// polynomial for atan on [0, 1] and octant symmetry. The robust boundary test calls
/// it 24 times per point, where std::atan2 took an eighth of the whole fill.
inline double
polarAngle(double x, double y)
{
  const double ax = std::abs(x), ay = std::abs(y);
  const bool steep = ay > ax;
  const double t = (steep ? ax : ay) / (steep ? ay : ax);
  const double t2 = t * t;
  double a = t * (0.99997726 +
                  t2 * (-0.33262347 + t2 * (0.19354346 + t2 * (-0.11643287 + t2 * (0.05265332 + t2 * -0.01172120)))));
  a = steep ? kHalfPi - a : a;
  a = x < 0.0 ? kPi - a : a;
  a = y < 0.0 ? kTwoPi - a : a;
  return a >= kTwoPi ? a - kTwoPi : a;
}

} // namespace

Eigen::Matrix<double, 3, 2>
tangentBasis(const Eigen::Vector3d& normal)
{
  const Eigen::Vector3d helper = std::abs(normal.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  Eigen::Matrix<double, 3, 2> basis;
  basis.col(0) = normal.cross(helper).normalized();
  basis.col(1) = normal.cross(basis.col(0));
  return basis;
}

TangentGap
largestTangentGap(const Eigen::Ref<const Eigen::Matrix2Xd>& offsets, std::vector<double>& scratch)
{
  TangentGap gap;
  // Every direction's angle first (a zero offset gives NaN, dropped next).
  const auto count = static_cast<std::size_t>(offsets.cols());
  scratch.resize(count);
  const double* xy = offsets.data();
  const Eigen::Index stride = offsets.outerStride();
  double* angle = scratch.data();
  for (std::size_t k = 0; k < count; ++k)
    angle[k] = polarAngle(xy[std::ptrdiff_t(k) * stride], xy[std::ptrdiff_t(k) * stride + 1]);
  std::size_t kept = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::Index c = static_cast<Eigen::Index>(k);
    if (offsets(0, c) != 0.0 || offsets(1, c) != 0.0)
      angle[kept++] = angle[k];
  }
  scratch.resize(kept);
  if (scratch.empty())
    return gap;
  double start = 0.0;
  const std::size_t n = scratch.size();
  if (n > kMaxBuckets) {
    std::sort(scratch.begin(), scratch.end());
    // Start with the wrap-around gap, which opens at the last direction.
    start = scratch.back();
    gap.angle = scratch.front() + kTwoPi - scratch.back();
    for (std::size_t k = 1; k < n; ++k) {
      const double width = scratch[k] - scratch[k - 1];
      if (width > gap.angle) {
        gap.angle = width;
        start = scratch[k - 1];
      }
    }
  }
  else {
    // No sort: n directions leave a gap of at least 2 pi / n, and two directions in
    // one of n buckets of that width are closer, so the largest gap runs between the
    // largest direction of a bucket and the smallest of the next non-empty one (the
    // maximum-gap argument). Same gaps in the same order as the sorted scan, so the
    // same result, ties included.
    double lo[kMaxBuckets], hi[kMaxBuckets];
    for (std::size_t b = 0; b < n; ++b) {
      lo[b] = std::numeric_limits<double>::infinity();
      hi[b] = -std::numeric_limits<double>::infinity();
    }
    const double scale = double(n) / kTwoPi;
    for (double a : scratch) {
      const std::size_t b = std::min(n - 1, static_cast<std::size_t>(a * scale));
      lo[b] = std::min(lo[b], a);
      hi[b] = std::max(hi[b], a);
    }
    std::size_t first = 0;
    while (!(lo[first] <= hi[first]))
      ++first;
    std::size_t last = n - 1;
    while (!(lo[last] <= hi[last]))
      --last;
    start = hi[last];
    gap.angle = lo[first] + kTwoPi - hi[last];
    double previous = hi[first];
    for (std::size_t b = first + 1; b <= last; ++b) {
      if (!(lo[b] <= hi[b]))
        continue;
      const double width = lo[b] - previous;
      if (width > gap.angle) {
        gap.angle = width;
        start = previous;
      }
      previous = hi[b];
    }
  }
  const double middle = start + 0.5 * gap.angle;
  gap.bisector = Eigen::Vector2d(std::cos(middle), std::sin(middle));
  return gap;
}

double
emptyCircleRadius(const Eigen::Ref<const Eigen::Matrix2Xd>& offsets, const Eigen::Vector2d& direction, double limit)
{
  // The circle of radius r centred at r d contains q when |q|^2 < 2 r (q . d); a
  // neighbour behind the apex bounds nothing.
  double radius = limit;
  const double dx = direction.x(), dy = direction.y();
  const double* xy = offsets.data();
  const Eigen::Index stride = offsets.outerStride();
  for (Eigen::Index k = 0; k < offsets.cols(); ++k) {
    const double x = xy[k * stride], y = xy[k * stride + 1];
    const double along = x * dx + y * dy;
    const double bound = (x * x + y * y) / (2.0 * (along > 0.0 ? along : 1.0));
    radius = along > 0.0 && bound < radius ? bound : radius;
  }
  return radius;
}

} // namespace crass
