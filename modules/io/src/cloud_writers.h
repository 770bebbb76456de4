#pragma once

// The format writers behind saveCloud, unguarded and unchecked: saveCloud (and every
// save* function through it) checks the cavity labels once and turns any failure into
// an IoError naming the file.

#include <crass/io/save_options.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>

namespace crass::detail {

void
writePlyCloud(const std::string& path,
              const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud,
              const SaveOptions& options);
void
writePcdCloud(const std::string& path,
              const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud,
              const SaveOptions& options);
void
writeObjCloud(const std::string& path,
              const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud,
              const SaveOptions& options);
void
writeXyzCloud(const std::string& path,
              const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud,
              const SaveOptions& options);

} // namespace crass::detail
