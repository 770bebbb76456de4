#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <cstdint>

namespace crass {

/// Near-uniform points on a sphere centred at the origin (a Fibonacci lattice), with
/// exact outward normals. The paper's test sphere is `makeSphere(500000, 100.0)`.
pcl::PointCloud<pcl::PointNormal>
makeSphere(std::size_t points, double radius);

/// Near-hexagonal points on the side of a cylinder (no caps: two open rims) around the
/// z axis, z in [-length / 2, length / 2]: rings of equally spaced points, every other
/// ring turned by half a step, rings sqrt(3)/2 of the in-ring step apart, about
/// `points` in all; exact outward (radial) normals.
pcl::PointCloud<pcl::PointNormal>
makeCylinder(std::size_t points, double radius, double length);

/// The sphere radius at which `points` lattice points lie about `spacing` apart.
double
sphereRadiusForSpacing(std::size_t points, double spacing);

/// A regular hexagonal grid in the z = 0 plane covering [0, width] x [0, height],
/// neighbours exactly `spacing` apart, normals +z (its AMD is `spacing`).
pcl::PointCloud<pcl::PointNormal>
makeHexPlane(double width, double height, double spacing);

/// Moves every point of `cloud` along its normal by a Gaussian offset of standard
/// deviation `sigma` (cloud units), normals unchanged (they stay those of the true
/// surface). Deterministic for a seed; `sigma` <= 0 leaves the cloud as it is.
void
addNormalNoise(pcl::PointCloud<pcl::PointNormal>& cloud, double sigma, std::uint64_t seed);

/// Nearest-neighbour spacing of a cloud: every point's distance to its nearest other
/// point (duplicates skipped), summarised.
struct SpacingStatistics {
  double min = 0.0;
  double max = 0.0;
  double mean = 0.0;
  double median = 0.0;
  /// Standard deviation over mean.
  double variation = 0.0;
  std::size_t points = 0;
};

/// The spacing statistics of `cloud`, from `sample` points chosen with a fixed seed
/// (every point when 0 or when the cloud is smaller).
SpacingStatistics
spacingStatistics(const pcl::PointCloud<pcl::PointNormal>& cloud, std::size_t sample = 0);

} // namespace crass
