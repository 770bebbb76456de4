#include <crass/assess/synthetic.h>

#include <cmath>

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

} // namespace crass
