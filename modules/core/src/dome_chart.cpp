#include <crass/core/dome_chart.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <vector>

namespace crass {

Eigen::Vector3d
DomeChart::toChart(const Eigen::Vector3d& world) const
{
  const Eigen::Vector3d d = world - centre;
  const double r = d.norm();
  if (!(r > 0.0))
    return {0.0, 0.0, -side * radius};
  const double a = d.dot(axis);
  const double b1 = d.dot(e1);
  const double b2 = d.dot(e2);
  const double s = std::hypot(b1, b2);
  const double theta = std::atan2(s, a);
  // R theta / s scales the direction's (e1, e2) part to the arc length R theta; it
  // tends to R / r on the axis.
  const double k = s > 1e-12 * r ? radius * theta / s : radius / r;
  return {k * b1, k * b2, side * (r - radius)};
}

Eigen::Vector3d
DomeChart::direction(const Eigen::Vector2d& xy) const
{
  const double s = xy.norm();
  const double theta = s / radius;
  if (!(s > 1e-12 * radius))
    return axis;
  return std::cos(theta) * axis + (std::sin(theta) / s) * (xy.x() * e1 + xy.y() * e2);
}

Eigen::Vector3d
DomeChart::toWorld(const Eigen::Vector3d& chart) const
{
  return centre + (radius + side * chart.z()) * direction(chart.head<2>());
}

void
DomeChart::jacobian(const Eigen::Vector3d& chart, Eigen::Vector3d& dx, Eigen::Vector3d& dy, Eigen::Vector3d& dz) const
{
  const Eigen::Vector2d xy = chart.head<2>();
  const double s = xy.norm();
  const double r = radius + side * chart.z();
  const Eigen::Vector3d d = direction(xy);
  dz = side * d;
  if (!(s > 1e-9 * radius)) {
    dx = (r / radius) * e1;
    dy = (r / radius) * e2;
    return;
  }
  // Along the meridian (radial in xy, unit u) the direction turns at 1 / R per unit of
  // chart length; across it (unit t) at sin(theta) / (R theta).
  const double theta = s / radius;
  const Eigen::Vector2d u = xy / s;
  const Eigen::Vector2d t(-u.y(), u.x());
  const Eigen::Vector3d ue = u.x() * e1 + u.y() * e2;
  const Eigen::Vector3d te = t.x() * e1 + t.y() * e2;
  const Eigen::Vector3d along = (-std::sin(theta) * axis + std::cos(theta) * ue) / radius;
  const Eigen::Vector3d across = (std::sin(theta) / s) * te;
  dx = r * (u.x() * along + t.x() * across);
  dy = r * (u.y() * along + t.y() * across);
}

Eigen::Vector3d
DomeChart::slopesToNormal(const Eigen::Vector3d& chart, const Eigen::Vector2d& slopes) const
{
  Eigen::Vector3d dx, dy, dz;
  jacobian(chart, dx, dy, dz);
  Eigen::Vector3d n = (dx + slopes.x() * dz).cross(dy + slopes.y() * dz);
  const double norm = n.norm();
  if (!(norm > 0.0) || !std::isfinite(norm))
    return Eigen::Vector3d::Zero();
  n /= norm;
  return n.dot(dz) < 0.0 ? Eigen::Vector3d(-n) : n;
}

bool
DomeChart::normalToSlopes(const Eigen::Vector3d& chart, const Eigen::Vector3d& normal, Eigen::Vector2d& slopes) const
{
  // The surface's tangents dx + z_x dz and dy + z_y dz are perpendicular to the
  // normal.
  Eigen::Vector3d dx, dy, dz;
  jacobian(chart, dx, dy, dz);
  const double nz = normal.dot(dz);
  if (std::abs(nz) < 0.5 * normal.norm() * dz.norm()) // steeper than 60 degrees
    return false;
  slopes << -normal.dot(dx) / nz, -normal.dot(dy) / nz;
  return slopes.allFinite();
}

namespace {

/// The point nearest to the lines through points.col(k) along normals.col(k), over
/// the columns `use`; false when the system is too badly conditioned.
bool
nearestToLines(const Eigen::Ref<const Eigen::Matrix3Xd>& points,
               const Eigen::Ref<const Eigen::Matrix3Xd>& normals,
               const std::vector<Eigen::Index>& use,
               double min_conditioning,
               Eigen::Vector3d& centre)
{
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (Eigen::Index k : use) {
    const Eigen::Vector3d n = normals.col(k);
    const Eigen::Matrix3d project = Eigen::Matrix3d::Identity() - n * n.transpose();
    a += project;
    b += project * points.col(k);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(a);
  if (eig.info() != Eigen::Success || !(eig.eigenvalues()(0) > min_conditioning * eig.eigenvalues()(2)))
    return false;
  centre = a.ldlt().solve(b);
  return centre.allFinite();
}

} // namespace

bool
fitDomeChart(const Eigen::Ref<const Eigen::Matrix3Xd>& points,
             const Eigen::Ref<const Eigen::Matrix3Xd>& normals,
             const Eigen::Vector3d& toward,
             double min_radius,
             DomeChart& chart,
             double min_conditioning)
{
  const Eigen::Index n = points.cols();
  if (n < 6 || normals.cols() != n)
    return false;
  std::vector<Eigen::Index> use;
  for (Eigen::Index k = 0; k < n; ++k)
    if (normals.col(k).allFinite() && std::abs(normals.col(k).squaredNorm() - 1.0) < 1e-3 && points.col(k).allFinite())
      use.push_back(k);
  if (use.size() < 6)
    return false;
  Eigen::Vector3d centre;
  if (!nearestToLines(points, normals, use, min_conditioning, centre))
    return false;
  // Once more without the lines farthest from the centre (strays of a noisy rim).
  std::vector<std::pair<double, Eigen::Index>> distance;
  distance.reserve(use.size());
  for (Eigen::Index k : use) {
    const Eigen::Vector3d q = centre - points.col(k);
    distance.emplace_back((q - q.dot(normals.col(k)) * normals.col(k)).squaredNorm(), k);
  }
  std::sort(distance.begin(), distance.end());
  std::vector<Eigen::Index> near;
  const std::size_t keep = distance.size() - distance.size() / 10;
  for (std::size_t k = 0; k < keep; ++k)
    near.push_back(distance[k].second);
  std::sort(near.begin(), near.end());
  if (!nearestToLines(points, normals, near, min_conditioning, centre))
    return false;

  const Eigen::Vector3d to = toward - centre;
  const double radius = to.norm();
  if (!(radius > min_radius) || !std::isfinite(radius))
    return false;
  double facing = 0.0;
  for (Eigen::Index k : near)
    facing += normals.col(k).dot((points.col(k) - centre).normalized());
  chart.centre = centre;
  chart.radius = radius;
  chart.axis = to / radius;
  chart.e1 = chart.axis.unitOrthogonal();
  chart.e2 = chart.axis.cross(chart.e1);
  chart.side = facing < 0.0 ? -1.0 : 1.0;
  return true;
}

} // namespace crass
