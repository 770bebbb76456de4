#pragma once

#include <Eigen/Core>

namespace crass {

/// A chart of directions from a centre point, for a cavity on a dome or in a bowl that
/// curves too far for a height field over one plane (the top of a shoulder, a heel,
/// the crown of a head; or a hollow seen from its open side). A world point p at
/// distance r from `centre` in direction d maps to
///   (x, y) = R theta (cos phi, sin phi),  z = side (r - R),
/// with theta the angle of d from `axis`, phi its azimuth from `e1` round it (the
/// azimuthal equidistant map of the sphere of radius R, which keeps lengths along the
/// meridians), and R the distance from the centre to the cavity. A height field
/// z(x, y) is then a surface r(d) seen from the centre; on a sphere round the centre
/// it is flat. `side` is +1 when the scan's normals face away from the centre (a
/// dome), -1 when they face it (a bowl), so chart +z is always the scan's outside.
struct DomeChart {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  /// Unit direction from the centre to the cavity; e1, e2 complete a right-handed
  /// frame.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX();
  Eigen::Vector3d e2 = Eigen::Vector3d::UnitY();
  double radius = 1.0;
  double side = 1.0;

  Eigen::Vector3d
  toChart(const Eigen::Vector3d& world) const;

  Eigen::Vector3d
  toWorld(const Eigen::Vector3d& chart) const;

  /// The unit direction from the centre of the chart point (x, y).
  Eigen::Vector3d
  direction(const Eigen::Vector2d& xy) const;

  /// The world unit normal, facing chart +z, of the height field through `chart` with
  /// slopes (dz/dx, dz/dy) there; zero where the chart is degenerate.
  Eigen::Vector3d
  slopesToNormal(const Eigen::Vector3d& chart, const Eigen::Vector2d& slopes) const;

  /// A world normal at `chart` as the chart slopes (dz/dx, dz/dy) of the surface with
  /// that normal (its side does not matter); false when it turns more than 60 degrees
  /// from the direction of the centre (no usable slope).
  bool
  normalToSlopes(const Eigen::Vector3d& chart, const Eigen::Vector3d& normal, Eigen::Vector2d& slopes) const;

private:
  /// Partial derivatives of the world point by chart x, y and z.
  void
  jacobian(const Eigen::Vector3d& chart, Eigen::Vector3d& dx, Eigen::Vector3d& dy, Eigen::Vector3d& dz) const;
};

/// Fits a dome chart to surface points and their unit normals (3 x K each): the centre
/// is the point nearest (least squares) to every normal line, solved once more without
/// the tenth of the lines farthest from the first estimate; `toward` (a point of the
/// cavity) fixes the axis and the radius, the normals' mean turn the side. False for
/// fewer than 6 normals, for normal lines too near parallel to meet (a flat patch: the
/// smallest eigenvalue of sum (I - n n^T) below `min_conditioning` times the largest),
/// or for a centre closer to `toward` than `min_radius`. Whether the surface is a
/// height field in the chart (a cylinder's normal lines meet the axis at many points,
/// a saddle's nowhere) is for the caller to check against the normals.
bool
fitDomeChart(const Eigen::Ref<const Eigen::Matrix3Xd>& points,
             const Eigen::Ref<const Eigen::Matrix3Xd>& normals,
             const Eigen::Vector3d& toward,
             double min_radius,
             DomeChart& chart,
             double min_conditioning = 0.05);

} // namespace crass
