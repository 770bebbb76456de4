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
  std::transform(extension.begin(),
                 extension.end(),
                 extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".ply")
    return CloudFormat::Ply;
  if (extension == ".pcd")
    return CloudFormat::Pcd;
  if (extension == ".obj")
    return CloudFormat::Obj;
  if (extension == ".xyz" || extension == ".txt" || extension == ".pts")
    return CloudFormat::Xyz;
  throw IoError(path + ": " +
                (extension.empty()
                     ? std::string("no file extension")
                     : "unknown point cloud extension '" + extension + "'") +
                " (expected .ply, .pcd, .obj, .xyz, .txt or .pts)");
}

LoadedCloud
loadCloud(const std::string& path)
{
  return detail::guarded(path, [&] {
    switch (formatFromPath(path)) {
    case CloudFormat::Ply:
      return loadPly(path);
    case CloudFormat::Pcd:
      return loadPcd(path);
    case CloudFormat::Obj:
      return loadObj(path);
    case CloudFormat::Xyz:
      break;
    }
    return loadXyz(path);
  });
}

void
saveCloud(const std::string& path,
          const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud,
          const SaveOptions& options)
{
  detail::guarded(path, [&] {
    switch (formatFromPath(path)) {
    case CloudFormat::Ply:
      return savePly(path, cloud, options);
    case CloudFormat::Pcd:
      return savePcd(path, cloud, options);
    case CloudFormat::Obj:
      return saveObj(path, cloud, options);
    case CloudFormat::Xyz:
      break;
    }
    saveXyz(path, cloud, options);
  });
}

} // namespace crass
