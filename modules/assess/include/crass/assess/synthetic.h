#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>

namespace crass {

/// Near-uniform points on a sphere centred at the origin (a Fibonacci lattice), with
/// exact outward normals. The paper's test sphere is `makeSphere(500000, 100.0)`.
pcl::PointCloud<pcl::PointNormal>
makeSphere(std::size_t points, double radius);

/// The sphere radius at which `points` lattice points lie about `spacing` apart.
double
sphereRadiusForSpacing(std::size_t points, double spacing);

/// A regular hexagonal grid in the z = 0 plane covering [0, width] x [0, height],
/// neighbours exactly `spacing` apart, normals +z (its AMD is `spacing`).
pcl::PointCloud<pcl::PointNormal>
makeHexPlane(double width, double height, double spacing);

} // namespace crass
