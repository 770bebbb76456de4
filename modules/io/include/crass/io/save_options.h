#pragma once

#include <vector>

namespace crass {

/// Which fields a writer stores, and in which encoding.
struct SaveOptions {
  /// Write normal_x, normal_y, normal_z (PLY: nx ny nz; OBJ: `vn` lines; XYZ: six
  /// columns).
  bool normals = true;
  /// Write r, g, b (PLY: uchar red green blue; PCD: packed `rgb`; OBJ: `v x y z r g b`
  /// with colours in 0-1). XYZ has no colour column and ignores it.
  bool colour = false;
  /// One integer label per point, written as the field `cavity` (PLY int, PCD I 4,
  /// XYZ: a seventh column, which also forces the three normal columns). Its size
  /// must equal the cloud's. OBJ cannot store it (see obj_io.h). Not owned.
  const std::vector<int>* cavity = nullptr;
  /// PLY: binary_little_endian, else ascii. PCD: binary, else ascii. OBJ and XYZ are
  /// always text.
  bool binary = true;
};

} // namespace crass
