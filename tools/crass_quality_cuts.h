#pragma once

// crass-quality: where cavities are cut (random, at named places, at folds, in
// concave places) and which of them are kept, of those a scan could show.

#include <crass/assess/artificial_cavities.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace crass::quality {

/// Adds cavities of `radius` (cycling blob, disc, ellipse) at `places`, in order, where
/// they keep `gap` from every other, until `limit` are added.
void
addPlacedCavities(const pcl::PointCloud<pcl::PointNormal>& cloud,
                  const std::vector<Eigen::Vector3d>& places,
                  double radius,
                  double gap,
                  std::uint64_t seed,
                  std::vector<ArtificialCavity>& cavities,
                  std::size_t limit = std::numeric_limits<std::size_t>::max());

/// Points where the surface folds most: over 3000 seeded points with a normal, the
/// largest angle between a point's normal and its neighbours' within 6 AMD; the 4 x
/// `count` strongest, strongest first.
std::vector<Eigen::Vector3d>
foldPlaces(const pcl::PointCloud<pcl::PointNormal>& cloud, double amd, std::size_t count, std::uint64_t seed);

/// Points where the surface is most concave at the scale `radius` (where a scanner's
/// view is occluded: an armpit, the crotch, under the chin, the back of a knee): over
/// 3000 seeded points with a normal, how far the centroid of their neighbours within
/// `radius` on the same side (normals within 90 degrees) lies out along the normal, in
/// units of `radius`; the 4 x `count` most concave with a positive score, most concave
/// first, none within `radius` of one before it.
std::vector<Eigen::Vector3d>
concavePlaces(const pcl::PointCloud<pcl::PointNormal>& cloud, double radius, std::size_t count, std::uint64_t seed);

/// The link of the cut's flood fill over `cloud`: 2.5 AMD (irregular sampling breaks a
/// 1.5 AMD neighbour graph), or 1.25 times the median distance of a point to its 8th
/// nearest neighbour where that is longer (scan lines 2.5 AMD apart, whose points are
/// closer along the line: a shorter link would cut one line's stretch, no hole).
/// Over a seeded sample of at most 4000 points.
double
cutLinkDistance(const pcl::PointCloud<pcl::PointNormal>& cloud, double amd);

/// Drops the cavities that reach within 4 AMD of a point of `rim` (an open rim of the
/// scan: such rims are not surrounded by the scan) and numbers the others 0, 1, ...
void
keepAwayFrom(const std::vector<Eigen::Vector3d>& rim, double amd, std::vector<ArtificialCavity>& cavities);

/// The ids of the cut cavities that lie on a part thinner than 2 AMD: more than a
/// quarter of their removed points have a kept point within 2 AMD whose normal faces
/// away from theirs and that lies more than 0.5 AMD behind them along their normal
/// (one side of a hand of the 10,000-point SMPL-X body; not the other face of a sharp
/// ridge beside them). At the
/// scan's spacing no hole shows there: its far side stands where a fill would go.
/// Removed points without a normal are not counted.
std::vector<int>
thinPartCavities(const ArtificialCut& cut, double amd);

} // namespace crass::quality
