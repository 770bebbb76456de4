#pragma once

#include <pcl/point_cloud.h>
#include <pcl/search/search.h>

#include <cstdint>

namespace crass {

/// How the average minimum distance (AMD) is estimated.
struct AmdParameters {
  /// Points sampled (the paper uses 5000, Sec. 4.2); all points when fewer.
  std::size_t sample_size = 5000;
  /// Seed of the sample; the same seed gives the same AMD on every platform.
  std::uint64_t seed = 5489;
};

/// Estimates the AMD of `cloud`: the mean distance from a seeded random sample of
/// `points` (finite points of the cloud) to their nearest other, non-coincident point.
/// `search` must already hold `cloud` (with any index subset containing `points`).
/// Returns 0 when no point has a non-coincident neighbour (empty cloud, a single point,
/// or all points duplicated).
///
/// \code
/// pcl::search::KdTree<pcl::PointNormal> tree;
/// tree.setInputCloud(cloud);
/// double amd = crass::estimateAmd(*cloud, crass::finiteIndices(*cloud), tree);
/// \endcode
template <typename PointT>
double
estimateAmd(const pcl::PointCloud<PointT>& cloud,
            const pcl::Indices& points,
            const pcl::search::Search<PointT>& search,
            const AmdParameters& parameters = AmdParameters());

} // namespace crass

#ifdef CRASS_NO_PRECOMPILE
#include <crass/filters/impl/amd_estimation.hpp>
#endif
