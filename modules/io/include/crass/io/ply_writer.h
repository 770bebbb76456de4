#pragma once

#include <pcl/point_cloud.h>

#include <string>
#include <vector>

namespace crass {

/// Writes `cloud` as a binary little-endian PLY: x y z (float), then nx ny nz when the
/// point type has normals, red green blue when it has colour, and an int `cavity` per
/// point when `cavity_labels` is given (its size must match). Atomic (temporary file,
/// then rename); throws IoError naming the file on failure.
template <typename PointT>
void
writePly(const std::string& path,
         const pcl::PointCloud<PointT>& cloud,
         const std::vector<int>* cavity_labels = nullptr);

} // namespace crass
