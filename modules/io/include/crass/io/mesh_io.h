#pragma once

#include <crass/io/loaded_cloud.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace crass {

/// What loadMesh returns: the vertices as loadCloud reads them, and the faces.
///
/// Faces become triangles: a polygon of n corners is split into the fan (0, k, k+1);
/// triangle strips (PLY `tristrips`, restarted at index -1) are expanded with the
/// winding alternating along the strip, and triangles that repeat a corner (the
/// strip's joints) are dropped. A PLY `range_grid` (one list of 0 or 1 vertex index
/// per cell, row by row, `obj_info num_cols` / `num_rows` giving its size) is kept as
/// it is in `grid`; turning it into triangles needs a length test against depth
/// jumps, which belongs to the caller.
struct LoadedMesh {
  LoadedCloud vertices;
  /// Vertex indices, each < vertices.cloud->size().
  std::vector<std::array<std::uint32_t, 3>> triangles;
  /// The range grid, when the file has one: `grid[row * grid_columns + column]` is
  /// the vertex of that cell or -1 for an empty cell. Empty otherwise.
  std::size_t grid_columns = 0;
  std::size_t grid_rows = 0;
  std::vector<std::int32_t> grid;
};

/// Reads a mesh by extension: PLY (the `vertex` element as loadPly reads it, plus the
/// `face` element's `vertex_indices` / `vertex_index` list, `tristrips`'
/// `vertex_indices` and `range_grid`'s `vertex_indices` / `vertex_ind`, ascii or
/// binary) or OBJ (`v`, `vn` as loadObj reads them, plus the vertex of each `f`
/// corner, `v`, `v/vt`, `v//vn` or `v/vt/vn`, negative indices counted back). A file
/// without faces gives no triangles. Throws IoError, one line naming the file, for
/// what the point readers reject, and for a face with fewer than 3 corners, a vertex
/// index out of range, a range grid cell with more than one index or a range grid
/// whose size the header does not give or that does not match its cell count.
///
/// \code
/// crass::LoadedMesh mesh = crass::loadMesh("bun_zipper.ply");
/// std::printf("%zu vertices, %zu triangles\n", mesh.vertices.cloud->size(),
///             mesh.triangles.size());
/// \endcode
LoadedMesh
loadMesh(const std::string& path);

} // namespace crass
