#pragma once

#include <crass/io/save_options.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>

namespace crass {

/// Writes `cloud` as PCD v0.7 with the fields `options` asks for: x y z (F 4),
/// normal_x normal_y normal_z (F 4), rgb (U 4, the packed 0xAARRGGBB word, as PCL
/// writes it), cavity (I 4). DATA binary when `options.binary`, else ascii with the
/// shortest decimal text that reads back to the same float. An organised cloud keeps
/// its WIDTH x HEIGHT. Atomic (saveCloud in the PCD format); throws IoError naming the
/// file (also when the cavity labels' size differs from the cloud's). binary_compressed is read, not written.
void
savePcd(const std::string& path, const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud, const SaveOptions& options = {});

} // namespace crass
