#pragma once

// Internal: the per-format halves of loadMesh and the face expansion they share.

#include <crass/io/mesh_io.h>

#include <array>
#include <string>
#include <vector>

namespace crass::detail {

/// Appends the fan (0, k, k+1) of a polygon's corners (indices not yet checked).
void
appendPolygon(const std::vector<long long>& corners, std::vector<std::array<long long, 3>>& triangles);

/// Appends the triangles of strips restarted at -1: triangle k of a strip is
/// (k, k+1, k+2), every second one reversed so that all keep one winding; triangles
/// that repeat a corner are dropped.
void
appendStrips(const std::vector<long long>& strips, std::vector<std::array<long long, 3>>& triangles);

/// loadMesh for PLY (ply_reader.cpp) and OBJ (obj_io.cpp); not guarded.
LoadedMesh
loadPlyMesh(const std::string& path);
LoadedMesh
loadObjMesh(const std::string& path);

} // namespace crass::detail
