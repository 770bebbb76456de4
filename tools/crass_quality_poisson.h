#pragma once

// crass-quality: Screened Poisson (PCL's pcl::Poisson) as a side-by-side baseline of a
// fill (issue 10). Each cut cavity is reconstructed from the kept points around it,
// and the part of the surface inside the hole becomes the baseline's new points, which
// crass::assessFill then measures exactly like crass's own fill.

#include <crass/assess/artificial_cavities.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>
#include <vector>

namespace crass::quality {

/// How the baseline reconstructs and which of its surface is the fill; lengths in AMD
/// of the cut cloud.
struct PoissonParameters {
  /// The octree depth, as for a reconstruction of the whole scan: its finest cells are
  /// 1.1 x `scan_extent` / 2^depth across (pcl::Poisson's bounding cube is 1.1 times
  /// the samples'). Each crop is reconstructed at the depth that gives cells no larger
  /// in its own cube (between 6 and `depth`), so cropping changes the run time, not the
  /// resolution. With `scan_extent` 0 the depth applies to each crop as it is.
  int depth = 10;
  /// The largest side of the complete scan's bounding box (cloud units).
  double scan_extent = 0.0;
  /// pcl::Poisson's screening weight and samples per node (PCL's defaults, 4 and 1).
  float point_weight = 4.0f;
  float samples_per_node = 1.0f;
  /// The input of a cavity's reconstruction: the kept points within its reach (the
  /// outline's largest distance from its centre) plus this margin of the centre.
  double crop_margin = 10.0;
  /// The hole's region: within the cavity's reach plus this margin of its axis (the
  /// normal through its centre), and within max(slab, half the reach) of its tangent
  /// plane (as `crass assess --mesh` finds a hole's points). The rest of the closed
  /// Poisson surface (around the crop's edge and behind it) is not part of the fill.
  double region_margin = 2.0;
  double slab = 3.0;
  /// Fill points are the reconstructed triangles sampled finely and thinned greedily
  /// (in triangle order) so that no two lie closer than `spacing`, and none closer than
  /// `spacing` to a kept point: a fill at about the scan's own sampling that meets the
  /// rim without piling up (greedy thinning at 0.8 AMD gives about the density of a
  /// hexagonal lattice of step 1 AMD, as measured on the sphere). With `vertices` the
  /// mesh's own vertices in the region farther than `spacing` from every kept point are
  /// taken instead, unthinned (the Poisson output as it is: its density falls off
  /// towards the hole's middle).
  double spacing = 0.8;
  bool vertices = false;
  /// Crops with fewer points are skipped.
  std::size_t min_crop_points = 50;
  /// pcl::Poisson::setThreads. One by default: with more, PCL 1.13's Poisson gives
  /// results that depend on the thread count, and on small crops it spends most of its
  /// time spinning at OpenMP barriers.
  int threads = 1;
};

/// The baseline's fill of every cavity.
struct PoissonFill {
  /// The new points with unit normals (the triangles', turned like the nearest kept
  /// point's), and the id of the cavity whose hole each lies in.
  pcl::PointCloud<pcl::PointNormal> points;
  std::vector<int> cavity;
  /// Cavities reconstructed, skipped (too few points, an empty mesh), wall time of all
  /// (crop, reconstruction, sampling; seconds), triangles made.
  std::size_t reconstructed = 0, skipped = 0;
  double seconds = 0.0;
  std::size_t triangles = 0;
  /// The smallest and largest depth the crops ran at (0 when none ran).
  int crop_depth_min = 0, crop_depth_max = 0;
};

/// Reconstructs each cavity of `cavities` from the points of `kept` (with oriented
/// normals, as the fill sees them) around it and returns the fill points inside the
/// holes. `amd` in cloud units. Deterministic for a thread count.
///
/// \code
/// crass::quality::PoissonParameters p;
/// p.depth = 10;
/// const auto fill = crass::quality::poissonFill(cut.kept, cut.cavities, amd, p);
/// pcl::PointCloud<pcl::PointNormal> filled = cut.kept;
/// filled += fill.points; // then crass::assessFill as for any fill
/// \endcode
PoissonFill
poissonFill(const pcl::PointCloud<pcl::PointNormal>& kept,
            const std::vector<ArtificialCavity>& cavities,
            double amd,
            const PoissonParameters& parameters = PoissonParameters());

} // namespace crass::quality
