#pragma once

#include <crass/io/loaded_cloud.h>
#include <crass/io/save_options.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>

namespace crass {

/// Reads the vertices of a Wavefront OBJ file: `v x y z` (a fourth value, w, is
/// ignored; `v x y z r g b` carries a colour in 0-1, clamped) and `vn nx ny nz`.
///
/// Normals, in this order of preference:
/// 1. when `f` lines carry normal indices (`v//vn` or `v/vt/vn`, negative indices
///    counted back from the current end), each vertex takes the first normal a face
///    gives it; vertices that no face gives one keep NaN normals;
/// 2. else, when there are as many `vn` as `v` lines, they are paired by index;
/// 3. else there are no normals.
/// Face indices come first because exporters such as the SMPL-X one write as many
/// `vn` as `v` lines in a different order, so pairing by index would be wrong there.
/// Colour counts only when every `v` line has one. Every other line (vt, g, o, s,
/// usemtl, mtllib, l, p, comments) is ignored; faces are not kept.
///
/// Throws IoError, one line naming the file and the line, for: an empty or
/// unreadable file, binary data (a NUL byte), a `v` line with fewer than 3, exactly
/// 5 or more than 7 values, a `vn` line with fewer than 3, a non-number, a bad face
/// index or one out of range.
LoadedCloud
loadObj(const std::string& path);

/// Writes `cloud` as OBJ: a comment, one `v x y z` line per point (`v x y z r g b`
/// with colours in 0-1 when `options.colour`), then one `vn` line per point when
/// `options.normals`; no faces, so loadObj pairs them by index. Floats are written
/// as the shortest text that reads back exactly. OBJ has no place for per-point
/// labels: when `options.cavity` is set, the labels are not stored and the file gets
/// the comment `# crass cavity labels not stored in OBJ`, so that a reader of the file
/// can tell. `options.binary` is ignored. Atomic; throws IoError naming the file.
void
saveObj(const std::string& path, const pcl::PointCloud<pcl::PointXYZRGBNormal>& cloud, const SaveOptions& options = {});

} // namespace crass
