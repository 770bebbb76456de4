#pragma once

#include <crass/io/loaded_cloud.h>
#include <crass/io/save_options.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>

namespace crass {

/// Reads a text file of points, one per line, with 3 columns (x y z), 6 (x y z nx ny
/// nz) or 7 (x y z nx ny nz cavity; the label an integer), separated by blanks or
/// commas. Text from `#` to the end of a line is a comment; blank lines are skipped.
/// The first data line sets the column count for the file. A file of comments only
/// gives an empty cloud.
///
/// Throws IoError, one line naming the file (and the line), for: an empty or
/// unreadable file, binary data (a NUL byte), a line with a column count other than
/// 3, 6 or 7 or other than the first data line's, a non-number, a cavity label
/// that is not an integer, or decimal commas (a comma between two digits on a line
/// whose columns are separated by blanks, as in `0,5 0,25 0,5`).
LoadedCloud
loadXyz(const std::string& path);

/// Writes `cloud` as text: a `#` line naming the columns, then x y z per point, plus
/// nx ny nz when `options.normals`, plus the cavity label when `options.cavity` is
/// set (seven columns, so the normals are written then too). Floats are the
/// shortest text that reads back exactly. There is no colour column:
/// `options.colour` and `options.binary` are ignored. Atomic; throws IoError naming
/// the file.
void
saveXyz(const std::string& path, const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud, const SaveOptions& options = {});

} // namespace crass
