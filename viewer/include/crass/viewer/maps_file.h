#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace crass {

/// The per-point maps of a boundary selection, as `crass fill` / `crass run` write
/// them when `outputs.maps` is set (a binary PLY, see
/// modules/pipeline/src/maps_writer.cpp), one entry per point of the cloud the
/// selection ran on.
struct PointMaps {
  /// Positions and normals (NaN normals when the file has none).
  pcl::PointCloud<pcl::PointNormal> points;
  /// The file had nx, ny and nz.
  bool has_normals = false;
  /// alpha_max, radians; NaN where it was not computed (points that failed the
  /// distance test, unless boundary_selection.all_wedge_angles was set).
  std::vector<float> alpha_max;
  /// |p - a|, cloud units; NaN where not computed.
  std::vector<float> centroid_offset;
  /// 1 for boundary points, else 0.
  std::vector<std::uint8_t> boundary;
  /// The cavity id of a boundary point that belongs to a cavity, else -1.
  std::vector<int> cavity;
  /// The maps of the robust boundary test, each empty when the file does not have it
  /// (maps written before that test): the radius of the largest empty circle through
  /// the point in its tangent plane, in units of the local spacing (NaN where not
  /// computed); the point's local sampling spacing h, cloud units (NaN where not
  /// computed); the boundary strength, 0 none, 1 weak (kept by hysteresis), 2 strong
  /// (see palette.h; other values are kept as read).
  std::vector<float> empty_circle;
  std::vector<float> local_spacing;
  std::vector<std::uint8_t> strength;

  std::size_t
  size() const
  {
    return points.size();
  }
};

/// Reads a maps PLY: the vertex element (ascii, binary_little_endian or
/// binary_big_endian, properties of any scalar type in any order) with at least
/// x y z alpha_max centroid_offset boundary cavity, and optionally nx ny nz,
/// empty_circle, local_spacing and strength (a strength outside 0-255 reads as 255,
/// unknown). Other vertex properties are ignored. Throws IoError
/// (crass/io/atomic_file.h), one line naming the file, for an unreadable or truncated
/// file, a bad header, a list property in the vertex element, or a missing field.
PointMaps
loadMaps(const std::string& path);

} // namespace crass
