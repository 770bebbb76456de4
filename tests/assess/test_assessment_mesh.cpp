#include "../support/grid_mesh.h"

#include <crass/assess/assessment_mesh.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

using namespace crass;

namespace {

using Cloud = pcl::PointCloud<pcl::PointNormal>;
using test::GridMesh;
using test::gridWithHole;

pcl::PointNormal
at(double x, double y, double z)
{
  return test::pointAt(x, y, z);
}

/// A closed thin slab: two n x n grids 0.2 apart (the lower one wound the other way)
/// joined round their borders, so that no edge is open.
GridMesh
closedSlab(int n)
{
  GridMesh m = gridWithHole(n, n, n); // no vertex in [n, n]^2: no hole
  const auto top = std::uint32_t(m.vertices.size());
  for (std::uint32_t v = 0; v < top; ++v) {
    pcl::PointNormal p = m.vertices[v];
    p.z = -0.2f;
    m.vertices.push_back(p);
  }
  const std::size_t faces = m.triangles.size();
  for (std::size_t t = 0; t < faces; ++t)
    m.triangles.push_back({m.triangles[t][0] + top, m.triangles[t][2] + top, m.triangles[t][1] + top});
  std::vector<std::uint32_t> ring;
  for (int i = 0; i < n; ++i)
    ring.push_back(std::uint32_t(i));
  for (int j = 1; j < n; ++j)
    ring.push_back(std::uint32_t(j * n + n - 1));
  for (int i = n - 2; i >= 0; --i)
    ring.push_back(std::uint32_t((n - 1) * n + i));
  for (int j = n - 2; j >= 1; --j)
    ring.push_back(std::uint32_t(j * n));
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const std::uint32_t a = ring[k], b = ring[(k + 1) % ring.size()];
    m.triangles.push_back({b, a, a + top});
    m.triangles.push_back({b, a + top, b + top});
  }
  return m;
}

} // namespace

TEST_CASE("meshBoundaryLoops: the outer rim and a hole of a grid", "[assessment_mesh]")
{
  const GridMesh m = gridWithHole(30, 10, 14); // a 5 x 5 vertex hole
  const std::vector<MeshBoundaryLoop> loops = meshBoundaryLoops(m.triangles, m.vertices.size());
  REQUIRE(loops.size() == 2);
  CHECK(loops[0].vertices.size() == 4 * 29); // the outer square, longest first
  CHECK(loops[1].vertices.size() == 4 * 6);  // around the hole: the square (9..15)
  for (const MeshBoundaryLoop& l : loops) {
    CHECK(l.closed);
    const std::set<std::uint32_t> distinct(l.vertices.begin(), l.vertices.end());
    CHECK(distinct.size() == l.vertices.size());
    // Consecutive vertices are grid neighbours.
    for (std::size_t k = 0; k < l.vertices.size(); ++k) {
      const auto& a = m.vertices[l.vertices[k]];
      const auto& b = m.vertices[l.vertices[(k + 1) % l.vertices.size()]];
      CHECK((a.getVector3fMap() - b.getVector3fMap()).norm() == Approx(1.0f));
    }
  }
  const GridMesh closed_check = gridWithHole(5, 100, 100); // no hole at all
  CHECK(meshBoundaryLoops(closed_check.triangles, closed_check.vertices.size()).size() == 1);
  CHECK(meshBoundaryLoops({}, 0).empty());
}

TEST_CASE("rangeGridTriangles: cells become triangles, depth jumps stay open", "[assessment_mesh]")
{
  GridMesh m = gridWithHole(20, 6, 8);
  const std::vector<MeshTriangle> t = rangeGridTriangles(m.grid, 20, 20, m.vertices);
  // Every full block gives 2 triangles; blocks with one missing corner give 1.
  CHECK(t.size() >= m.triangles.size());
  CHECK(meshBoundaryLoops(t, m.vertices.size()).size() == 2);
  // Lift the right half far away: the step between the halves is not bridged.
  for (auto& p : m.vertices)
    if (p.x > 14.5f)
      p.z = 50.0f;
  const std::vector<MeshTriangle> cut = rangeGridTriangles(m.grid, 20, 20, m.vertices);
  CHECK(cut.size() < t.size());
  CHECK(meshBoundaryLoops(cut, m.vertices.size()).size() == 3);
  CHECK_THROWS_AS(rangeGridTriangles(m.grid, 20, 19, m.vertices), std::invalid_argument);
}

TEST_CASE("assessMeshFill: a filled hole, false fills on the surface and past the rim", "[assessment_mesh]")
{
  const GridMesh m = gridWithHole(40, 15, 24); // hole interior about 11 x 11
  MeshAssessmentInput in;
  in.vertices = &m.vertices;
  in.triangles = &m.triangles;
  MeshAssessmentParameters p;
  p.amd = 1.0;

  // Nothing added: the hole is found, not filled.
  Cloud filled = m.vertices;
  in.filled = &filled;
  MeshAssessment a = assessMeshFill(in, p);
  REQUIRE(a.loops.size() == 2);
  CHECK(a.loops[0].kind == "outer rim");
  CHECK(a.loops[1].kind == "hole");
  CHECK(a.holes == 1);
  CHECK(a.holes_filled == 0);
  CHECK(a.coverage == 0.0);
  CHECK(a.loops[1].samples > 300); // 0.5 spacing grid over ~11 x 11
  CHECK(a.new_points == 0);

  // The hole filled at spacing 1 (slightly curved), plus 10 points on the intact
  // surface (0.2 above its faces: on faces), 4 points 3 above it (false fills) and 6
  // in the plane beyond the outer rim (false fills past the rim).
  for (double y = 14.5; y <= 24.5; y += 1.0)
    for (double x = 14.5; x <= 24.5; x += 1.0)
      filled.push_back(at(x, y, 0.3 * std::sin(0.3 * x)));
  const std::size_t hole_points = filled.size() - m.vertices.size();
  for (int k = 0; k < 10; ++k)
    filled.push_back(at(3.5 + k, 3.5, 0.2));
  for (int k = 0; k < 4; ++k)
    filled.push_back(at(5.5 + k, 30.5, 3.0));
  for (int k = 0; k < 6; ++k)
    filled.push_back(at(45.0 + k, 20.0, 0.0));
  a = assessMeshFill(in, p);
  CHECK(a.new_points == hole_points + 20);
  CHECK(a.in_holes == hole_points);
  CHECK(a.on_faces == 10);
  CHECK(a.loops[1].new_points == hole_points);
  CHECK(a.loops[1].filled);
  CHECK(a.holes_filled == 1);
  CHECK(a.loops[1].coverage > 0.95);
  CHECK(a.false_fill == 10);
  CHECK(a.past_rim == 6);
  // Each new point's place, in order: the hole's, then 10 on faces, 4 off the surface
  // and 6 past the rim.
  REQUIRE(a.places.size() == a.new_points);
  CHECK(std::count(a.places.begin(), a.places.begin() + std::ptrdiff_t(hole_points), MeshPointPlace::Hole) ==
        std::ptrdiff_t(hole_points));
  const auto place = [&](std::size_t k) { return a.places[hole_points + k]; };
  for (std::size_t k = 0; k < 10; ++k)
    CHECK(place(k) == MeshPointPlace::Face);
  for (std::size_t k = 10; k < 14; ++k)
    CHECK(place(k) == MeshPointPlace::FalseFill);
  for (std::size_t k = 14; k < 20; ++k)
    CHECK(place(k) == MeshPointPlace::PastRim);
  CHECK(a.added_share == Approx(double(hole_points + 20) / double(m.vertices.size())));

  // Half the hole filled: about half covered.
  Cloud half = m.vertices;
  for (double y = 14.5; y <= 24.5; y += 1.0)
    for (double x = 14.5; x <= 19.5; x += 1.0)
      half.push_back(at(x, y, 0.0));
  in.filled = &half;
  a = assessMeshFill(in, p);
  CHECK(a.loops[1].coverage > 0.4);
  CHECK(a.loops[1].coverage < 0.75);
  CHECK(a.false_fill == 0);

  // Labels pick the new points when given; a size mismatch is an error.
  std::vector<int> labels(half.size(), -1);
  in.filled_labels = &labels;
  CHECK(assessMeshFill(in, p).new_points == 0);
  labels.pop_back();
  CHECK_THROWS_AS(assessMeshFill(in, p), std::invalid_argument);
}

TEST_CASE("a mesh with holes only has no outer rim", "[assessment_mesh]")
{
  // The outer square holds 44 of the 44 + 28 open edges: the outer rim by default, a
  // hole when the rim must hold 90 % of them.
  GridMesh m = gridWithHole(12, 3, 8);
  MeshAssessmentInput in;
  in.vertices = &m.vertices;
  in.triangles = &m.triangles;
  in.filled = &m.vertices;
  MeshAssessmentParameters p;
  p.amd = 1.0;
  CHECK(assessMeshFill(in, p).loops[0].kind == "outer rim");
  p.outer_rim_edge_share = 0.9;
  const MeshAssessment a = assessMeshFill(in, p);
  REQUIRE(a.loops.size() == 2);
  CHECK(a.loops[0].kind == "hole");
  CHECK(a.holes == 2);
}

TEST_CASE("assessMeshFill: a closed mesh has no rim to fill past", "[assessment_mesh]")
{
  const GridMesh m = closedSlab(20);
  REQUIRE(meshBoundaryLoops(m.triangles, m.vertices.size()).empty());
  // Points 3 beyond the slab's edge, in its plane: sideways of the nearest vertices,
  // which past the edge of an open sheet would be past its rim.
  Cloud filled = m.vertices;
  for (int k = 0; k < 5; ++k)
    filled.push_back(at(22.0, 6.0 + k, -0.1));
  MeshAssessmentInput in;
  in.vertices = &m.vertices;
  in.triangles = &m.triangles;
  in.filled = &filled;
  MeshAssessmentParameters p;
  p.amd = 1.0;
  MeshAssessment a = assessMeshFill(in, p);
  CHECK(a.loops.empty());
  CHECK(a.false_fill == 5);
  CHECK(a.past_rim == 0);
  CHECK(std::count(a.places.begin(), a.places.end(), MeshPointPlace::FalseFill) == 5);

  // The top sheet alone is open: the same points lie past its rim.
  GridMesh sheet = gridWithHole(20, 20, 20);
  Cloud open = sheet.vertices;
  for (int k = 0; k < 5; ++k)
    open.push_back(at(22.0, 6.0 + k, 0.0));
  in.vertices = &sheet.vertices;
  in.triangles = &sheet.triangles;
  in.filled = &open;
  a = assessMeshFill(in, p);
  CHECK(a.past_rim == 5);
}

TEST_CASE("assessMeshFill: over the faces of a coarse mesh is not past its rim", "[assessment_mesh]")
{
  // A sheet of unit triangles measured at an AMD of 0.25 (a dense sampling of a coarse
  // mesh): points 0.6 (2.4 AMD) over the middle of its faces are far from every vertex
  // and sideways of the nearest one, yet over the surface, not past its rim; the same
  // height 2 beyond its edge is.
  const GridMesh m = gridWithHole(20, 20, 20);
  Cloud filled = m.vertices;
  for (int k = 0; k < 6; ++k)
    filled.push_back(at(4.5 + 2.0 * k, 8.5, 0.6));
  for (int k = 0; k < 3; ++k)
    filled.push_back(at(21.0, 6.5 + 2.0 * k, 0.0));
  MeshAssessmentInput in;
  in.vertices = &m.vertices;
  in.triangles = &m.triangles;
  in.filled = &filled;
  MeshAssessmentParameters p;
  p.amd = 0.25;
  const MeshAssessment a = assessMeshFill(in, p);
  CHECK(a.new_points == 9);
  CHECK(a.on_faces == 0);
  CHECK(a.false_fill == 9);
  CHECK(a.past_rim == 3);
  for (std::size_t s = 0; s < 6; ++s)
    CHECK(a.places[s] == MeshPointPlace::FalseFill);
  for (std::size_t s = 6; s < 9; ++s)
    CHECK(a.places[s] == MeshPointPlace::PastRim);
}
