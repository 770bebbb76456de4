#include <crass/core/wedge_angle.h>

#include <algorithm>
#include <cmath>

namespace crass {

namespace {
constexpr double kTwoPi = 2.0 * EIGEN_PI;
}

double
maxAngularGap(std::vector<double>& polar_angles)
{
  if (polar_angles.size() < 2)
    return kTwoPi;
  for (double& a : polar_angles) {
    a = std::fmod(a, kTwoPi);
    if (a < 0.0)
      a += kTwoPi;
    if (a >= kTwoPi) // a tiny negative angle rounds up to exactly 2 pi
      a -= kTwoPi;
  }
  std::sort(polar_angles.begin(), polar_angles.end());
  // The wrap-around gap, from the last direction back to the first.
  double gap = polar_angles.front() + kTwoPi - polar_angles.back();
  for (std::size_t k = 1; k < polar_angles.size(); ++k)
    gap = std::max(gap, polar_angles[k] - polar_angles[k - 1]);
  return gap;
}

double
maxWedgeAngle(const Eigen::Ref<const Eigen::Matrix2Xd>& offsets)
{
  std::vector<double> angles;
  angles.reserve(static_cast<std::size_t>(offsets.cols()));
  for (Eigen::Index k = 0; k < offsets.cols(); ++k) {
    const double x = offsets(0, k);
    const double y = offsets(1, k);
    if (x != 0.0 || y != 0.0)
      angles.push_back(std::atan2(y, x));
  }
  return maxAngularGap(angles);
}

} // namespace crass
