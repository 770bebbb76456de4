#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>
#include <vector>

namespace crass {

/// What a reader returns: the points in file order, which optional fields the file
/// had, and a short name of the encoding.
///
/// Fields the file did not have take fixed values: normals are NaN (so they cannot
/// be mistaken for real ones), colour is white (r = g = b = 255) and alpha 255 unless
/// the file has an alpha, curvature 0. Points whose coordinates are NaN are kept in
/// place; `cloud->is_dense` tells whether all x, y, z are finite. A PCD file keeps
/// its WIDTH x HEIGHT organisation; every other cloud is one row.
struct LoadedCloud {
  /// Never null after a successful load (it may hold 0 points).
  pcl::PointCloud<pcl::PointXYZRGBNormal>::Ptr cloud;
  /// The file had all three normal components (for OBJ: at least one vertex got a
  /// normal; vertices without one have NaN normals).
  bool has_normals = false;
  /// The file had red, green and blue (or a packed rgb / rgba field).
  bool has_colour = false;
  /// The per-point integer field `cavity`, one per point, when the file had one;
  /// else empty.
  std::vector<int> cavity;
  /// The encoding: "ply ascii", "ply binary_little_endian", "ply binary_big_endian",
  /// "pcd ascii", "pcd binary", "pcd binary_compressed", "obj", "xyz 3 columns",
  /// "xyz 6 columns" or "xyz 7 columns".
  std::string format;
};

} // namespace crass
