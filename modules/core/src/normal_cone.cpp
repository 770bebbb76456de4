#include <crass/core/normal_cone.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace crass {

namespace {

constexpr int kSteps = 256;

/// The smallest-ball centre of the columns of `points` listed in `use`.
Eigen::Vector3d
ballCentre(const Eigen::Ref<const Eigen::Matrix3Xd>& points, const std::vector<Eigen::Index>& use)
{
  // Start at the mean (closer than any single point), then step towards the
  // farthest point by 1 / (t + 1).
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (Eigen::Index k : use)
    c += points.col(k);
  c /= double(use.size());
  for (int t = 1; t <= kSteps; ++t) {
    Eigen::Index far = use.front();
    double worst = -1.0;
    for (Eigen::Index k : use) {
      const double d2 = (points.col(k) - c).squaredNorm();
      if (d2 > worst) {
        worst = d2;
        far = k;
      }
    }
    c += (points.col(far) - c) / double(t + 1);
  }
  return c;
}

NormalCone
coneOf(const Eigen::Ref<const Eigen::Matrix3Xd>& normals, const std::vector<Eigen::Index>& use)
{
  NormalCone cone;
  if (use.empty())
    return cone;
  const Eigen::Vector3d c = ballCentre(normals, use);
  if (!(c.norm() > 1e-9))
    return cone;
  cone.axis = c.normalized();
  double lowest = 1.0;
  for (Eigen::Index k : use)
    lowest = std::min(lowest, normals.col(k).dot(cone.axis));
  cone.half_angle = std::acos(std::clamp(lowest, -1.0, 1.0));
  cone.ok = lowest > 0.0;
  return cone;
}

} // namespace

NormalCone
narrowestNormalCone(const Eigen::Ref<const Eigen::Matrix3Xd>& normals, double trim)
{
  std::vector<Eigen::Index> use;
  use.reserve(static_cast<std::size_t>(normals.cols()));
  for (Eigen::Index k = 0; k < normals.cols(); ++k)
    if (normals.col(k).allFinite() && normals.col(k).squaredNorm() > 0.5)
      use.push_back(k);
  NormalCone cone = coneOf(normals, use);
  const auto drop = static_cast<std::size_t>(std::floor(std::clamp(trim, 0.0, 0.49) * double(use.size())));
  if (drop == 0 || !(cone.axis.allFinite()) || use.empty())
    return cone;
  // Keep the normals nearest the first axis (ties by index: deterministic).
  const Eigen::Vector3d axis = cone.axis;
  std::stable_sort(use.begin(), use.end(),
                   [&](Eigen::Index a, Eigen::Index b) { return normals.col(a).dot(axis) > normals.col(b).dot(axis); });
  use.resize(use.size() - drop);
  std::sort(use.begin(), use.end());
  return coneOf(normals, use);
}

} // namespace crass
