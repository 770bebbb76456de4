#pragma once

// crass-quality: which loops the fill reported belong to which cut cavity.

#include <crass/filters/cavity.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <vector>

namespace crass::quality {

/// How reported loops are matched to cut cavities; lengths in AMD.
struct MatchParameters {
  /// A boundary point lies on a cut cavity's rim when its nearest removed original
  /// belongs to that cavity and is within this distance.
  double rim_distance = 3.0;
  /// A loop lies on a cavity's rim when at least this share of its boundary points do.
  double loop_share = 0.5;
  /// A cavity's rim points are the kept points within this distance of its removed
  /// originals; a loop follows the rim when it comes within `rim_distance` of at least
  /// `rim_share` of them.
  double rim_band = 2.0;
  double rim_share = 0.7;
};

/// Per cut cavity and in total, what the fill's loops did.
struct MatchResult {
  /// Per cut cavity (in the order of the truth ids given): the loops on its rim, and
  /// whether exactly one of them is closed and follows the whole rim, and whether
  /// one of them was filled.
  std::vector<std::vector<int>> loops_of;
  /// Per cut cavity with exactly one loop on its rim: the share of its rim points that
  /// loop comes within rim_distance of (NaN otherwise).
  std::vector<double> rim_reached;
  std::vector<bool> found;
  std::vector<bool> filled;
  std::size_t cut = 0, found_count = 0, filled_count = 0;
  /// Loops reported, closed ones, filled ones on no cut cavity's rim.
  std::size_t loops = 0, closed = 0, false_fills = 0;
  /// The ids of those filled loops on no cut cavity's rim (splitFalseFills tells the
  /// false fills among them from the gap fills).
  std::vector<int> unmatched_filled;
};

/// Matches the fill's loops (`sets`: boundary indices into `scan`; `reports`: their
/// status, matched by id) to the cut cavities (`truth` points with `truth_cavity` ids,
/// one entry per id in `cavity_ids`). `kept` is the cut cloud the rims are found in.
MatchResult
matchLoops(const pcl::PointCloud<pcl::PointNormal>& kept,
           const pcl::PointCloud<pcl::PointNormal>& truth,
           const std::vector<int>& truth_cavity,
           const std::vector<int>& cavity_ids,
           const pcl::PointCloud<pcl::PointNormal>& scan,
           const std::vector<Cavity>& sets,
           const std::vector<CavityReport>& reports,
           double amd,
           const MatchParameters& parameters = MatchParameters());

} // namespace crass::quality
