#pragma once

#include <Eigen/Core>

namespace crass {

/// The narrowest cone round a set of unit normals: its axis is the direction that the
/// normals turn least from (the one minimising the largest angle), and `half_angle`
/// that largest angle, in radians.
struct NormalCone {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double half_angle = 0.0;
  /// False for no normals, or normals that no open half-space holds (half_angle would
  /// be 90 degrees or more).
  bool ok = false;
};

/// The narrowest cone round `normals` (3 x n, unit columns; zero columns are skipped).
/// `trim` in [0, 0.5) first drops that share of the normals farthest from the cone of
/// all, once (a few flipped normals on a noisy rim), and returns the cone of the rest.
///
/// The axis is the direction of the centre of the smallest ball round the normals
/// (for points on the unit sphere, the smallest cap and the smallest ball share their
/// centre's direction), found by Badoiu and Clarkson's iteration, whose 256 steps
/// here bound the ball's radius by 1 + 1/16 times the smallest; deterministic.
NormalCone
narrowestNormalCone(const Eigen::Ref<const Eigen::Matrix3Xd>& normals, double trim = 0.0);

} // namespace crass
