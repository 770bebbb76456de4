#pragma once

#include <crass/io/loaded_cloud.h>

#include <string>

namespace crass {

/// Reads a PCD file (DATA ascii, binary or binary_compressed) into a LoadedCloud.
///
/// The header lines VERSION, FIELDS (or COLUMNS), SIZE, TYPE, COUNT (default 1),
/// WIDTH, HEIGHT (default 1), VIEWPOINT (ignored), POINTS (default WIDTH x HEIGHT)
/// and DATA are read; `#` lines are comments. Fields read, of any TYPE/SIZE (I, U 1-8
/// bytes; F 4 or 8): x y z; normal_x normal_y normal_z (or nx ny nz); curvature;
/// rgb (a 4-byte word 0x00RRGGBB, U or F; alpha is set to 255) or rgba
/// (0xAARRGGBB); cavity (an integer, or a float holding a whole number). Other
/// fields, padding `_` and any COUNT included, are skipped. NaN points are kept, and
/// the cloud keeps WIDTH x HEIGHT. binary_compressed is LZF (see lzf.h) over the
/// fields stored one after the other.
///
/// Throws IoError, one line naming the file (and the line for header and ascii
/// errors), for: an empty or unreadable file, an unknown keyword, SIZE/TYPE/COUNT
/// lists that do not match FIELDS, an impossible TYPE/SIZE pair, POINTS other than
/// WIDTH x HEIGHT, no x, y or z field, data shorter than declared, bad LZF data, a
/// non-number, an ascii line with the wrong number of values or extra lines.
LoadedCloud
loadPcd(const std::string& path);

} // namespace crass
