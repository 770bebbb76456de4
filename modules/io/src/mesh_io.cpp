#include "mesh_readers.h"
#include "point_fields.h"

#include <crass/io/atomic_file.h>
#include <crass/io/cloud_io.h>
#include <crass/io/mesh_io.h>

namespace crass {

void
detail::appendPolygon(const std::vector<long long>& corners, std::vector<std::array<long long, 3>>& triangles)
{
  for (std::size_t k = 1; k + 1 < corners.size(); ++k)
    triangles.push_back({corners[0], corners[k], corners[k + 1]});
}

void
detail::appendStrips(const std::vector<long long>& strips, std::vector<std::array<long long, 3>>& triangles)
{
  std::size_t start = 0;
  for (std::size_t i = 0; i <= strips.size(); ++i) {
    if (i < strips.size() && strips[i] >= 0)
      continue;
    // strips[start, i) is one strip.
    for (std::size_t k = start; k + 2 < i; ++k) {
      const long long a = strips[k], b = strips[k + 1], c = strips[k + 2];
      if (a == b || b == c || a == c)
        continue;
      if ((k - start) % 2 == 0)
        triangles.push_back({a, b, c});
      else
        triangles.push_back({b, a, c});
    }
    start = i + 1;
  }
}

LoadedMesh
loadMesh(const std::string& path)
{
  return detail::guarded(path, [&] {
    switch (formatFromPath(path)) {
    case CloudFormat::Ply: return detail::loadPlyMesh(path);
    case CloudFormat::Obj: return detail::loadObjMesh(path);
    default: break;
    }
    throw IoError(path, "meshes are read from PLY or OBJ files only");
  });
}

} // namespace crass
