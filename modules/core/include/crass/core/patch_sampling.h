#pragma once

#include <crass/core/bezier_patch.h>

#include <Eigen/Core>

namespace crass {

/// Patch samples in the patch's local frame.
struct PatchSamples {
  /// 3 x n positions.
  Eigen::Matrix3Xd positions;
  /// 3 x n unit normals (du x dv, zero where degenerate).
  Eigen::Matrix3Xd normals;
};

/// Samples `patch` on a regular grid of the local xy plane over `domain`, with a
/// spacing of at most `step` (the grid is centred in the domain), and keeps the
/// samples whose evaluated local xy lies inside `polygon` (2 x k, the clip of paper
/// Sec. 3.7: the convex hull of the projected boundary, or an ordered outline) or
/// within `border_tolerance` of its border.
PatchSamples
samplePatchInPolygon(const BezierPatch& patch,
                     const UvDomain& domain,
                     const Eigen::Ref<const Eigen::Matrix2Xd>& polygon,
                     double step,
                     double border_tolerance = 0.0);

/// `count` points spread evenly along the border of the rectangle `domain`
/// (2 x count, local xy), the paper's set R from which the surrounding points are
/// found. The first point sits half a spacing from the corner `domain.min`.
Eigen::Matrix2Xd
rectangleBorderPoints(const UvDomain& domain, int count);

} // namespace crass
