#pragma once

#include <Eigen/Core>

#include <vector>

namespace crass {

/// Largest angular gap between consecutive directions around an apex, including the
/// wrap-around gap from the last direction back to the first (paper Sec. 3.5,
/// alpha_max). `polar_angles` holds angles in radians in any order and any range;
/// it is sorted in place (reduced to [0, 2 pi)). Returns 2 pi for zero or one angle.
double
maxAngularGap(std::vector<double>& polar_angles);

/// alpha_max of an apex from the in-plane offsets of its neighbours (2 x n, apex at
/// the origin). Zero offsets (duplicates of the apex) carry no direction and are
/// ignored. Returns radians in (0, 2 pi]; pi/3 for a regular hexagon.
double
maxWedgeAngle(const Eigen::Ref<const Eigen::Matrix2Xd>& offsets);

} // namespace crass
