#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace crass {

/// A disc-shaped artificial cavity (paper Sec. 4.1): the points within `radius` of
/// `centre` on the sheet that faces `normal`.
struct DiscCavity {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double radius = 0.0;
};

/// The result of cutting cavities out of a cloud.
struct CutResult {
  pcl::PointCloud<pcl::PointNormal> kept;
  pcl::PointCloud<pcl::PointNormal> removed;
  /// Cavity index (into the cavity list) of each removed point.
  std::vector<int> removed_cavity;
};

/// Removes from `cloud` the points of every cavity: within the cavity radius of its
/// centre and with a normal less than 90 degrees from the cavity normal (so a cut never
/// goes through to the far side of a thin shell). Kept points stay in input order.
CutResult
cutCavities(const pcl::PointCloud<pcl::PointNormal>& cloud, const std::vector<DiscCavity>& cavities);

/// `count` non-overlapping disc cavities centred on random points of `cloud`, radii
/// uniform in [min_radius, max_radius], with at least `gap` between the rims of any two.
/// Fewer are returned when no room is left after many tries. Deterministic for a seed.
std::vector<DiscCavity>
randomDiscCavities(const pcl::PointCloud<pcl::PointNormal>& cloud,
                   std::size_t count,
                   double min_radius,
                   double max_radius,
                   double gap,
                   std::uint64_t seed);

} // namespace crass
