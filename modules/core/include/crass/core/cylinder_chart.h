#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace crass {

/// The unrolled surface of a cylinder as a chart for a cavity that is no height field
/// over one plane (round a neck, a limb, a torso's flank): a world point p maps to
/// (x, y, z) = (R theta, t, rho - R), with t the position along the axis, rho the
/// distance from it and theta the angle round it from `e1`. A height field z(x, y)
/// in the chart is a surface that wraps round the axis.
struct CylinderChart {
  /// A point on the axis, level with the cavity.
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  /// Unit axis; e1 points from the axis towards the cavity, e2 = axis x e1.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX();
  Eigen::Vector3d e2 = Eigen::Vector3d::UnitY();
  double radius = 1.0;

  Eigen::Vector3d
  toChart(const Eigen::Vector3d& world) const;

  Eigen::Vector3d
  toWorld(const Eigen::Vector3d& chart) const;

  /// A world direction at chart point `chart` expressed as chart slopes (dz/dx,
  /// dz/dy) of the surface with that normal; false when the normal lies in the
  /// cylinder's tangent plane there (no height field).
  bool
  normalToSlopes(const Eigen::Vector3d& chart, const Eigen::Vector3d& normal, Eigen::Vector2d& slopes) const;
};

/// Fits the chart's cylinder to surface points and their unit normals (3 x K each):
/// the axis is the direction most nearly perpendicular to every normal (smallest
/// eigenvector of sum n n^T), the circle the algebraic least-squares circle of the
/// points projected along it. `toward` (a point of the cavity) fixes e1 and the
/// origin's height. False when the normals single out no axis (a dome: the two
/// smallest eigenvalues within a factor of `min_axis_ratio`) or the circle is
/// degenerate.
bool
fitCylinderChart(const Eigen::Ref<const Eigen::Matrix3Xd>& points,
                 const Eigen::Ref<const Eigen::Matrix3Xd>& normals,
                 const Eigen::Vector3d& toward,
                 CylinderChart& chart,
                 double min_axis_ratio = 4.0);

} // namespace crass
