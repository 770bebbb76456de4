#pragma once

#include <crass/io/save_options.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>
#include <vector>

namespace crass {

/// Writes `cloud` as a binary little-endian PLY: x y z (float), then nx ny nz when the
/// point type has normals, red green blue (uchar) when it has colour, and an int
/// `cavity` per point when `cavity_labels` is given (its size must match). Atomic
/// (temporary file, then rename); throws IoError naming the file on failure.
/// Instantiated for pcl::PointXYZ, pcl::PointNormal and pcl::PointXYZRGBNormal.
///
/// \code
/// crass::writePly("filled.ply", out, &filling.getCavityLabels());
/// \endcode
template <typename PointT>
void
writePly(const std::string& path,
         const pcl::PointCloud<PointT>& cloud,
         const std::vector<int>* cavity_labels = nullptr);

/// Writes `cloud` as PLY with the fields `options` asks for: x y z (float), nx ny nz
/// (float), red green blue (uchar), cavity (int); binary_little_endian when
/// `options.binary`, else ascii with the shortest decimal text that reads back to the
/// same float. Atomic; throws IoError naming the file (also when the cavity labels'
/// size differs from the cloud's).
void
savePly(const std::string& path, const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud, const SaveOptions& options = {});

} // namespace crass
