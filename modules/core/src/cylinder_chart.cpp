#include <crass/core/cylinder_chart.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <cmath>

namespace crass {

Eigen::Vector3d
CylinderChart::toChart(const Eigen::Vector3d& world) const
{
  const Eigen::Vector3d q = world - origin;
  const double t = q.dot(axis);
  const double a = q.dot(e1);
  const double b = q.dot(e2);
  return {radius * std::atan2(b, a), t, std::hypot(a, b) - radius};
}

Eigen::Vector3d
CylinderChart::toWorld(const Eigen::Vector3d& chart) const
{
  const double theta = chart.x() / radius;
  const double rho = radius + chart.z();
  return origin + chart.y() * axis + rho * (std::cos(theta) * e1 + std::sin(theta) * e2);
}

bool
CylinderChart::normalToSlopes(const Eigen::Vector3d& chart,
                              const Eigen::Vector3d& normal,
                              Eigen::Vector2d& slopes) const
{
  // The surface rho(theta, t) has normal along radial - (rho_theta / rho) tangential
  // - rho_t axis; with x = R theta, dz/dx = rho_theta / R.
  const double theta = chart.x() / radius;
  const Eigen::Vector3d radial = std::cos(theta) * e1 + std::sin(theta) * e2;
  const Eigen::Vector3d tangential = axis.cross(radial);
  double nr = normal.dot(radial);
  double nt = normal.dot(tangential);
  double na = normal.dot(axis);
  if (nr < 0.0) { // the normal's side does not matter
    nr = -nr;
    nt = -nt;
    na = -na;
  }
  if (nr < 0.5) // steeper than 60 degrees in the chart
    return false;
  const double rho = radius + chart.z();
  slopes << -(rho / radius) * nt / nr, -na / nr;
  return true;
}

bool
fitCylinderChart(const Eigen::Ref<const Eigen::Matrix3Xd>& points,
                 const Eigen::Ref<const Eigen::Matrix3Xd>& normals,
                 const Eigen::Vector3d& toward,
                 CylinderChart& chart,
                 double min_axis_ratio)
{
  const Eigen::Index n = points.cols();
  if (n < 6 || normals.cols() != n)
    return false;
  const Eigen::Matrix3d scatter = normals * normals.transpose() / double(n);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  if (eig.info() != Eigen::Success)
    return false;
  const Eigen::Vector3d values = eig.eigenvalues(); // ascending
  if (!(values(1) > min_axis_ratio * values(0)))
    return false;
  chart.axis = eig.eigenvectors().col(0).normalized();

  // The circle: x^2 + y^2 + D x + E y + F = 0 by least squares, in a basis of the
  // plane perpendicular to the axis.
  Eigen::Vector3d u = chart.axis.unitOrthogonal();
  Eigen::Vector3d v = chart.axis.cross(u);
  const Eigen::Vector3d mean = points.rowwise().mean();
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd b(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Vector3d q = points.col(k) - mean;
    const double x = q.dot(u);
    const double y = q.dot(v);
    a.row(k) << x, y, 1.0;
    b(k) = -(x * x + y * y);
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(b);
  const Eigen::Vector2d centre(-0.5 * c(0), -0.5 * c(1));
  const double r2 = centre.squaredNorm() - c(2);
  if (!c.allFinite() || !(r2 > 0.0))
    return false;
  chart.radius = std::sqrt(r2);
  const Eigen::Vector3d axis_point = mean + centre.x() * u + centre.y() * v;
  const Eigen::Vector3d to = toward - axis_point;
  chart.origin = axis_point + to.dot(chart.axis) * chart.axis;
  Eigen::Vector3d radial = to - to.dot(chart.axis) * chart.axis;
  if (!(radial.norm() > 1e-9 * chart.radius))
    return false;
  chart.e1 = radial.normalized();
  chart.e2 = chart.axis.cross(chart.e1);
  return std::isfinite(chart.radius);
}

} // namespace crass
