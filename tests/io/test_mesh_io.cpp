#include "fixtures.h"

#include <crass/io/mesh_io.h>

#include <algorithm>
#include <map>
#include <set>

using namespace test_io;

namespace {

using Triangle = std::array<std::uint32_t, 3>;

/// The triangle with its corners rotated so the smallest comes first (winding kept).
Triangle
canonical(Triangle t)
{
  std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  return t;
}

/// Edges used by exactly one triangle; a closed surface has none.
std::size_t
openEdges(const std::vector<Triangle>& triangles)
{
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const Triangle& t : triangles)
    for (int k = 0; k < 3; ++k) {
      const auto a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  std::size_t open = 0;
  for (const auto& [edge, n] : uses)
    open += n == 1;
  return open;
}

std::string
littleEndianInts(const std::vector<std::int32_t>& values)
{
  std::string bytes(values.size() * 4, '\0');
  std::memcpy(bytes.data(), values.data(), bytes.size());
  return bytes;
}

} // namespace

TEST_CASE("PLY faces: triangles and a quad split into a fan", "[mesh_io]")
{
  TempDir dir;
  writeBytes(dir.file("q.ply"), "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
                                "property float z\nelement face 2\nproperty uchar flags\n"
                                "property list uchar int vertex_indices\nend_header\n"
                                "0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n"
                                "7 4 0 1 2 3\n7 3 1 4 2\n");
  const crass::LoadedMesh mesh = crass::loadMesh(dir.file("q.ply"));
  REQUIRE(mesh.vertices.cloud->size() == 5);
  CHECK(mesh.vertices.cloud->at(2).y == 1.0f);
  REQUIRE(mesh.triangles.size() == 3);
  CHECK(mesh.triangles[0] == Triangle{0, 1, 2});
  CHECK(mesh.triangles[1] == Triangle{0, 2, 3});
  CHECK(mesh.triangles[2] == Triangle{1, 4, 2});
  CHECK(mesh.grid.empty());
  // The point reader still reads the vertices only.
  CHECK(crass::loadCloud(dir.file("q.ply")).cloud->size() == 5);
}

TEST_CASE("PLY tristrips expand with one winding and restart at -1", "[mesh_io]")
{
  // A 2 x 3 vertex grid as one strip, then a restart and a lone triangle.
  std::string header = "ply\nformat binary_little_endian 1.0\nelement vertex 7\n"
                       "property float x\nproperty float y\nproperty float z\n"
                       "element tristrips 1\nproperty list int int vertex_indices\nend_header\n";
  std::vector<float> xyz{0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 2, 0, 0, 2, 1, 0, 5, 5, 0};
  std::string bytes(xyz.size() * 4, '\0');
  std::memcpy(bytes.data(), xyz.data(), bytes.size());
  bytes += littleEndianInts({10, 0, 1, 2, 3, 4, 5, -1, 4, 5, 6});
  TempDir dir;
  writeBytes(dir.file("s.ply"), header + bytes);
  const crass::LoadedMesh mesh = crass::loadMesh(dir.file("s.ply"));
  REQUIRE(mesh.triangles.size() == 5);
  // Every triangle of the grid strip faces the same way (normal -z for this order).
  for (std::size_t t = 0; t < 4; ++t) {
    const auto& c = *mesh.vertices.cloud;
    const Triangle& tri = mesh.triangles[t];
    const Eigen::Vector3f a = c[tri[0]].getVector3fMap(), b = c[tri[1]].getVector3fMap(),
                          d = c[tri[2]].getVector3fMap();
    CHECK((b - a).cross(d - a).z() < 0.0f);
  }
  CHECK(canonical(mesh.triangles[4]) == Triangle{4, 5, 6});
  // The grid strip covers the 2 x 1 cells without a gap: 6 open edges around it.
  CHECK(openEdges({mesh.triangles.begin(), mesh.triangles.begin() + 4}) == 6);
}

TEST_CASE("PLY range_grid cells are kept with the grid size", "[mesh_io]")
{
  TempDir dir;
  writeBytes(dir.file("r.ply"), "ply\nformat ascii 1.0\nobj_info num_cols 3\nobj_info num_rows 2\n"
                                "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                                "element range_grid 6\nproperty list uchar int vertex_indices\nend_header\n"
                                "0 0 0\n1 0 0\n0 1 0\n2 1 0\n"
                                "1 0\n1 1\n0\n1 2\n0\n1 3\n");
  const crass::LoadedMesh mesh = crass::loadMesh(dir.file("r.ply"));
  CHECK(mesh.grid_columns == 3);
  CHECK(mesh.grid_rows == 2);
  CHECK(mesh.grid == std::vector<std::int32_t>{0, 1, -1, 2, -1, 3});
  CHECK(mesh.triangles.empty());
}

TEST_CASE("OBJ faces with slashes, negative indices and polygons", "[mesh_io]")
{
  TempDir dir;
  writeBytes(dir.file("m.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
                                "f 1/1/1 2/1/1 3/1/1 4/1/1\nf -4//1 -2//1 -1//1\n");
  const crass::LoadedMesh mesh = crass::loadMesh(dir.file("m.obj"));
  CHECK(mesh.vertices.has_normals);
  REQUIRE(mesh.triangles.size() == 3);
  CHECK(mesh.triangles[1] == Triangle{0, 2, 3});
  CHECK(mesh.triangles[2] == Triangle{0, 2, 3});
}

TEST_CASE("bad meshes give one line naming the file", "[mesh_io]")
{
  TempDir dir;
  const std::string ply_head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                               "property float y\nproperty float z\nelement face 1\n"
                               "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
  const auto failure = [&](const std::string& name, const std::string& text) {
    writeBytes(dir.file(name), text);
    try {
      crass::loadMesh(dir.file(name));
    }
    catch (const crass::IoError& e) {
      const std::string what = e.what();
      CHECK(what.find(name) != std::string::npos);
      CHECK(what.find('\n') == std::string::npos);
      return what;
    }
    FAIL("no error for " << name);
    return std::string();
  };
  CHECK(failure("range.ply", ply_head + "3 0 1 3\n").find("out of range") != std::string::npos);
  CHECK(failure("two.ply", ply_head + "2 0 1\n").find("corners") != std::string::npos);
  CHECK(failure("short.ply", ply_head + "3 0 1\n").find("shorter") != std::string::npos);
  CHECK(failure("grid.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                            "property float z\nelement range_grid 2\nproperty list uchar int vertex_indices\n"
                            "end_header\n0 0 0\n1 0\n0\n")
            .find("num_cols") != std::string::npos);
  CHECK(failure("f.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n").find("does not exist") != std::string::npos);
  CHECK(failure("g.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n").find("3 corners") != std::string::npos);
  CHECK(failure("x.xyz", "0 0 0\n").find("PLY or OBJ") != std::string::npos);
}

TEST_CASE("the real meshes in shared/data: faces, strips and the range grid", "[mesh_io][shared_data]")
{
  const std::string dir = sharedDataDir();
  if (dir.empty()) {
    WARN("shared data folder not found (set CRASS_SHARED_DATA to point at it): skipping");
    return;
  }
  // Triangle counts and open-edge counts as SOURCES.md lists them.
  struct Expect {
    const char* name;
    std::size_t triangles;
    std::size_t open_edges;
  };
  for (const Expect& e : {Expect{"igea.ply", 268686, 0}, Expect{"stanford_bunny_zipper.ply", 69451, 223},
                          Expect{"flame_head_scan.obj", 94445, 751}, Expect{"nefertiti_lowres.obj", 70000, 0}}) {
    const std::string path = dir + "/" + e.name;
    if (!std::filesystem::exists(path)) {
      WARN(path << " is missing: skipped");
      continue;
    }
    INFO(e.name);
    const crass::LoadedMesh mesh = crass::loadMesh(path);
    CHECK(mesh.triangles.size() == e.triangles);
    CHECK(openEdges(mesh.triangles) == e.open_edges);
  }
  const std::string range = dir + "/stanford_bunny_rangescan_bun000.ply";
  if (std::filesystem::exists(range)) {
    const crass::LoadedMesh mesh = crass::loadMesh(range);
    CHECK(mesh.grid_columns == 512);
    CHECK(mesh.grid_rows == 400);
    REQUIRE(mesh.grid.size() == 512u * 400u);
    std::set<std::int32_t> used;
    for (std::int32_t v : mesh.grid)
      if (v >= 0)
        used.insert(v);
    CHECK(used.size() == mesh.vertices.cloud->size()); // every vertex in one cell
  }
}
