#include <crass/assess/synthetic.h>
#include <crass/core/average_minimum_distance.h>
#include <crass/core/random.h>

#include <pcl/kdtree/kdtree_flann.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace crass {

pcl::PointCloud<pcl::PointNormal>
makeSphere(std::size_t points, double radius)
{
  pcl::PointCloud<pcl::PointNormal> cloud;
  cloud.resize(points);
  const double golden_angle = EIGEN_PI * (3.0 - std::sqrt(5.0));
  for (std::size_t i = 0; i < points; ++i) {
    // Equal-area latitude bands, longitude advanced by the golden angle.
    const double z = 1.0 - (2.0 * double(i) + 1.0) / double(points);
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = golden_angle * double(i);
    const Eigen::Vector3d n(rho * std::cos(phi), rho * std::sin(phi), z);
    pcl::PointNormal& p = cloud[i];
    p.getVector3fMap() = (radius * n).cast<float>();
    p.getNormalVector3fMap() = n.cast<float>();
    p.curvature = 0.0f;
  }
  return cloud;
}

pcl::PointCloud<pcl::PointNormal>
makeCylinder(std::size_t points, double radius, double length)
{
  // A hexagonal lattice of step d covers sqrt(3)/2 d^2 per point.
  const double area = 2.0 * EIGEN_PI * radius * length;
  const double step = std::sqrt(area / (double(std::max<std::size_t>(points, 1)) * std::sqrt(3.0) / 2.0));
  const int per_ring = std::max(3, static_cast<int>(std::lround(2.0 * EIGEN_PI * radius / step)));
  const double row_step = std::sqrt(3.0) / 2.0 * (2.0 * EIGEN_PI * radius / per_ring);
  const int rings = std::max(1, static_cast<int>(std::floor(length / row_step)) + 1);
  pcl::PointCloud<pcl::PointNormal> cloud;
  cloud.reserve(static_cast<std::size_t>(rings) * static_cast<std::size_t>(per_ring));
  const double z0 = -0.5 * double(rings - 1) * row_step;
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < per_ring; ++k) {
      const double phi = 2.0 * EIGEN_PI * (double(k) + (r % 2 ? 0.5 : 0.0)) / double(per_ring);
      const Eigen::Vector3d n(std::cos(phi), std::sin(phi), 0.0);
      pcl::PointNormal p;
      p.getVector3fMap() = (radius * n + Eigen::Vector3d(0.0, 0.0, z0 + r * row_step)).cast<float>();
      p.getNormalVector3fMap() = n.cast<float>();
      p.curvature = 0.0f;
      cloud.push_back(p);
    }
  return cloud;
}

double
sphereRadiusForSpacing(std::size_t points, double spacing)
{
  // A hexagonal lattice of spacing d covers sqrt(3)/2 d^2 per point.
  const double area = double(points) * std::sqrt(3.0) / 2.0 * spacing * spacing;
  return std::sqrt(area / (4.0 * EIGEN_PI));
}

pcl::PointCloud<pcl::PointNormal>
makeHexPlane(double width, double height, double spacing)
{
  pcl::PointCloud<pcl::PointNormal> cloud;
  const double row_step = spacing * std::sqrt(3.0) / 2.0;
  const int rows = static_cast<int>(std::floor(height / row_step)) + 1;
  const int cols = static_cast<int>(std::floor(width / spacing)) + 1;
  cloud.reserve(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
  for (int r = 0; r < rows; ++r) {
    const double shift = (r % 2) ? 0.5 * spacing : 0.0;
    for (int c = 0; c < cols; ++c) {
      const double x = c * spacing + shift;
      if (x > width)
        continue;
      pcl::PointNormal p;
      p.x = static_cast<float>(x);
      p.y = static_cast<float>(r * row_step);
      p.z = 0.0f;
      p.normal_x = p.normal_y = 0.0f;
      p.normal_z = 1.0f;
      p.curvature = 0.0f;
      cloud.push_back(p);
    }
  }
  return cloud;
}

void
addNormalNoise(pcl::PointCloud<pcl::PointNormal>& cloud, double sigma, std::uint64_t seed)
{
  if (!(sigma > 0.0))
    return;
  SplitMix64 random(seed);
  for (pcl::PointNormal& p : cloud) {
    // Box-Muller on the platform-independent generator.
    const double u1 = 1.0 - random.uniform(); // (0, 1]
    const double u2 = random.uniform();
    const double g = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * EIGEN_PI * u2);
    const Eigen::Vector3d n = p.getNormalVector3fMap().cast<double>();
    if (n.allFinite())
      p.getVector3fMap() = (p.getVector3fMap().cast<double>() + sigma * g * n).cast<float>();
  }
}

SpacingStatistics
spacingStatistics(const pcl::PointCloud<pcl::PointNormal>& cloud, std::size_t sample)
{
  SpacingStatistics s;
  if (cloud.size() < 2)
    return s;
  pcl::KdTreeFLANN<pcl::PointNormal> tree;
  tree.setInputCloud(cloud.makeShared());
  const std::vector<std::size_t> picked = sampleIndices(cloud.size(), sample == 0 ? cloud.size() : sample, 7);
  std::vector<double> d;
  d.reserve(picked.size());
  pcl::Indices nn;
  std::vector<float> d2;
  for (std::size_t i : picked) {
    if (tree.nearestKSearch(cloud[i], 8, nn, d2) <= 0)
      continue;
    for (float x : d2)
      if (x > 0.0f) {
        d.push_back(std::sqrt(double(x)));
        break;
      }
  }
  if (d.empty())
    return s;
  s.points = d.size();
  double sum = 0.0;
  double sum2 = 0.0;
  for (double x : d) {
    sum += x;
    sum2 += x * x;
  }
  s.mean = sum / double(d.size());
  s.variation = std::sqrt(std::max(0.0, sum2 / double(d.size()) - s.mean * s.mean)) / s.mean;
  s.min = *std::min_element(d.begin(), d.end());
  s.max = *std::max_element(d.begin(), d.end());
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  s.median = d[d.size() / 2];
  return s;
}

} // namespace crass
