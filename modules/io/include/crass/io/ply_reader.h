#pragma once

#include <crass/io/loaded_cloud.h>

#include <string>

namespace crass {

/// Reads the `vertex` element of a PLY file (ascii, binary_little_endian or
/// binary_big_endian) into a LoadedCloud.
///
/// Vertex properties read, of any scalar type (char/int8 ... double/float64):
/// x y z; nx ny nz or normal_x normal_y normal_z; red green blue (also r g b,
/// diffuse_red ...; integer types are 0-255, float types 0-1) and alpha; curvature;
/// cavity (an integer, or a float holding a whole number). Other vertex properties,
/// list properties included, are skipped. Other elements (faces, tristrips,
/// range_grid, ...) are walked past when they come before the vertices and not read
/// at all after them. Normals or colour count only when all three components are
/// present. Comments and obj_info lines are ignored.
///
/// Binary files are read in one go and decoded field by field with memcpy.
/// Throws IoError, one line naming the file (and, for ascii, the line), for: an empty
/// or unreadable file, a bad or unterminated header, no vertex element, no x, y or z,
/// data shorter than the header declares, a non-number, a vertex line with too few
/// or too many values, or non-blank text after the last element of an ascii file.
/// Extra bytes after the last element of a binary file are ignored.
///
/// \code
/// crass::LoadedCloud scan = crass::loadPly("scan.ply");
/// if (!scan.has_normals) { /* estimate them */ }
/// \endcode
LoadedCloud
loadPly(const std::string& path);

} // namespace crass
