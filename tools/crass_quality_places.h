#pragma once

// crass-quality: where a fill's new points lie on the true surface, and which of the
// loops on no cut cavity's rim are false fills.

#include "crass_quality_match.h"

#include <crass/assess/assessment.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <vector>

namespace crass::quality {

/// One new point: the loop that added it, and whether it strays off the true surface
/// or past an open rim.
struct NewPointPlace {
  int loop = -1;
  bool stray = false;
};

/// The new points of one fill, placed.
struct NewPointPlaces {
  /// Per new point (the filled cloud's points with a loop label >= 0 and a finite
  /// position, in its order: the order of Assessment::points).
  std::vector<NewPointPlace> points;
  /// New points past an open rim.
  std::size_t past_rim = 0;
  /// The surface has no open rim: given as closed, or a mesh without open edges.
  bool closed = false;
};

/// Places the new points of `filled` (`labels`: -1 for kept points, else the loop id).
/// With a mesh of the complete scan they are placed on it as `crass assess --mesh`
/// does: in one of its real holes or within 1 AMD of a face they are on the surface,
/// else they stray, and lie past its open rim when also outside its footprint; so fills
/// of the scan's real holes and of its sampling gaps are kept apart from points past
/// the rim, which the footprint test alone cannot tell from them. Without a mesh a
/// point strays when `assessed` (assessFill's points, same order) finds it off the
/// surface or past an open rim, and a `closed` surface has none past a rim. Throws
/// std::logic_error when `assessed` does not hold one entry per new point.
NewPointPlaces
placeNewPoints(const pcl::PointCloud<pcl::PointNormal>& filled,
               const std::vector<int>& labels,
               const std::vector<NewPointError>& assessed,
               const SurfaceMesh& mesh,
               bool closed,
               double amd,
               unsigned threads);

/// The filled loops on no cut cavity's rim, split.
struct FillSplit {
  /// Loops whose new points (all but `stray_share`) lie on the true surface: a gap of
  /// the scan's own sampling, one of its real holes.
  std::size_t gap_fills = 0;
  /// The others, and those that added no point.
  std::size_t false_fills = 0;
};

/// Splits `match.unmatched_filled` by the places of their new points.
FillSplit
splitFalseFills(const MatchResult& match, const NewPointPlaces& places, double stray_share = 0.1);

} // namespace crass::quality
