#include "cloud_writers.h"
#include "point_fields.h"

#include <crass/io/cloud_io.h>
#include <crass/io/obj_io.h>
#include <crass/io/pcd_reader.h>
#include <crass/io/pcd_writer.h>
#include <crass/io/ply_reader.h>
#include <crass/io/ply_writer.h>
#include <crass/io/xyz_io.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace crass {

CloudFormat
formatFromPath(const std::string& path)
{
  std::string extension;
  try {
    extension = std::filesystem::path(path).extension().string();
  }
  catch (const std::exception&) {
    extension.clear();
  }
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".ply")
    return CloudFormat::Ply;
  if (extension == ".pcd")
    return CloudFormat::Pcd;
  if (extension == ".obj")
    return CloudFormat::Obj;
  if (extension == ".xyz" || extension == ".txt" || extension == ".pts")
    return CloudFormat::Xyz;
  throw IoError(path, (extension.empty() ? std::string("no file extension")
                                         : "unknown point cloud extension '" + extension + "'") +
                          " (expected .ply, .pcd, .obj, .xyz, .txt or .pts)");
}

CloudFormat
formatFromName(const std::string& name)
{
  try {
    return formatFromPath("x." + name);
  }
  catch (const IoError&) {
    throw IoError("unknown point cloud format '" + name + "' (expected ply, pcd, obj or xyz)");
  }
}

LoadedCloud
loadCloud(const std::string& path, CloudFormat format)
{
  const std::string& source = path == "-" ? kStdinPath : path;
  return detail::guarded(source, [&] {
    switch (format) {
    case CloudFormat::Ply: return loadPly(source);
    case CloudFormat::Pcd: return loadPcd(source);
    case CloudFormat::Obj: return loadObj(source);
    case CloudFormat::Xyz: break;
    }
    return loadXyz(source);
  });
}

LoadedCloud
loadCloud(const std::string& path)
{
  return loadCloud(path, formatFromPath(path));
}

void
saveCloud(const std::string& path,
          const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud,
          const SaveOptions& options,
          CloudFormat format)
{
  const std::string& target = path == "-" ? kStdoutPath : path;
  detail::guarded(target, [&] {
    detail::checkCavityLabels(target, cloud.size(), options.cavity);
    switch (format) {
    case CloudFormat::Ply: return detail::writePlyCloud(target, cloud, options);
    case CloudFormat::Pcd: return detail::writePcdCloud(target, cloud, options);
    case CloudFormat::Obj: return detail::writeObjCloud(target, cloud, options);
    case CloudFormat::Xyz: break;
    }
    detail::writeXyzCloud(target, cloud, options);
  });
}

void
saveCloud(const std::string& path, const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud, const SaveOptions& options)
{
  saveCloud(path, cloud, options, formatFromPath(path));
}

} // namespace crass
