#pragma once

#include <crass/io/atomic_file.h>
#include <crass/io/loaded_cloud.h>
#include <crass/io/save_options.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>

namespace crass {

/// The point cloud file formats crass reads and writes.
enum class CloudFormat { Ply, Pcd, Obj, Xyz };

/// The format named by the file extension: .ply, .pcd, .obj, or .xyz / .txt / .pts
/// (text columns), in any letter case. Throws IoError naming the path for any other
/// extension or none.
CloudFormat
formatFromPath(const std::string& path);

/// The format named by `name`: "ply", "pcd", "obj" or "xyz" (also "txt", "pts"), in
/// any letter case, as `--format` takes it. Throws IoError for any other name.
CloudFormat
formatFromName(const std::string& name);

/// Reads a point cloud, choosing the reader by extension (loadPly, loadPcd, loadObj,
/// loadXyz; their headers list the fields and encodings each understands). Throws
/// IoError, and nothing else, with one line naming the file (and the line number
/// for text formats) and what is wrong.
///
/// \code
/// crass::LoadedCloud scan = crass::loadCloud("scan.ply");
/// std::printf("%zu points (%s)%s\n", scan.cloud->size(), scan.format.c_str(),
///             scan.has_normals ? ", with normals" : "");
/// \endcode
LoadedCloud
loadCloud(const std::string& path);

/// Reads a point cloud in the given format, whatever the extension; `path` "-" (or
/// kStdinPath) reads standard input to its end.
LoadedCloud
loadCloud(const std::string& path, CloudFormat format);

/// Writes a point cloud in the format of its extension with the fields `options`
/// asks for (savePly, savePcd, saveObj, saveXyz), always atomically: the file is
/// written next to `path` under a temporary name and renamed only when complete, so
/// `path` is never left half written. Throws IoError naming the file.
///
/// \code
/// crass::SaveOptions options;
/// options.cavity = &labels;
/// crass::saveCloud("filled.ply", *cloud, options);
/// \endcode
void
saveCloud(const std::string& path,
          const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud,
          const SaveOptions& options = {});

/// Writes a point cloud in the given format, whatever the extension; `path` "-" (or
/// kStdoutPath) writes to standard output, in place (a failure may leave part of it
/// written there).
void
saveCloud(const std::string& path,
          const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud,
          const SaveOptions& options,
          CloudFormat format);

} // namespace crass
