#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace crass {

struct RunState;

/// The per-point values of a boundary selection that a maps file holds besides the
/// points, one entry per point of the cloud the selection ran on.
struct MapsValues {
  /// alpha_max, radians; NaN where it was not computed (points that failed the
  /// distance test, unless boundary_selection.all_wedge_angles was set).
  std::vector<float> alpha_max;
  /// |p - a|, cloud units; NaN where not computed.
  std::vector<float> centroid_offset;
  /// 1 for boundary points, else 0.
  std::vector<std::uint8_t> boundary;
  /// The cavity id of a boundary point that belongs to a cavity, else -1.
  std::vector<int> cavity;
  /// The maps of the robust boundary test, all three empty when the file does not
  /// have them (the paper's test ran, or maps written before the robust test): the
  /// radius of the largest empty circle through the point in its tangent plane, in
  /// units of the local spacing (NaN where not computed); the point's local sampling
  /// spacing h, cloud units (NaN where not computed); the boundary strength, 0 none,
  /// 1 weak (kept by hysteresis), 2 strong (other values are kept as read).
  std::vector<float> empty_circle;
  std::vector<float> local_spacing;
  std::vector<std::uint8_t> strength;
};

/// The maps of the last boundary selection of a run, per point of the cloud it ran on
/// (empty without one): alpha_max and the centroid offset NaN where not computed, the
/// boundary flags, the cavity ids of the cavities' boundary points, and the robust
/// test's maps when it ran.
MapsValues
mapsOf(const RunState& state);

/// A maps file as read: the points with their normals, and the values.
struct PointMaps : MapsValues {
  /// Positions and normals (NaN normals when the file has none).
  pcl::PointCloud<pcl::PointNormal> points;
  /// The file had nx, ny and nz.
  bool has_normals = false;

  std::size_t
  size() const
  {
    return points.size();
  }
};

/// Writes a maps file, the PLY that `crass fill` / `crass run` write when
/// `outputs.maps` is set and `crass-view --maps` reads: one vertex per point of
/// `points` with x y z nx ny nz, alpha_max, centroid_offset (float), boundary (uchar),
/// cavity (int), then empty_circle, local_spacing (float) and strength (uchar) when
/// `values` has the robust test's maps; a comment line names the units. Binary
/// little endian (host order), or ascii when `binary` is false. Every value vector
/// must have one entry per point (the robust ones: all three, or none). Atomic;
/// throws IoError naming the file. Instantiated for pcl::PointNormal and
/// pcl::PointXYZRGBNormal.
///
/// \code
/// crass::saveMaps("scan_maps.ply", *cloud, values);
/// \endcode
template <typename PointT>
void
saveMaps(const std::string& path, const pcl::PointCloud<PointT>& points, const MapsValues& values, bool binary = true);

/// Reads a maps file through crass::io's PLY reader (any encoding, any scalar types,
/// properties in any order, other properties and elements ignored): x y z alpha_max
/// centroid_offset boundary cavity are required; nx ny nz, empty_circle,
/// local_spacing and strength are optional (a strength outside 0-255 reads as 255,
/// unknown; a negative or non-finite cavity as -1; a non-zero boundary as 1). Throws
/// IoError (crass/io/atomic_file.h), one line naming the file, for what the PLY
/// reader refuses (crass/io/ply_columns.h) or a missing required property.
PointMaps
loadMaps(const std::string& path);

} // namespace crass
