#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace crass {

using MeshTriangle = std::array<std::uint32_t, 3>;

/// One boundary loop of a triangle mesh: the vertices along its open edges, in order.
struct MeshBoundaryLoop {
  std::vector<std::uint32_t> vertices;
  /// The walk came back to its first vertex (false when the open edges end at a
  /// vertex with no unused open edge left, on a non-manifold mesh).
  bool closed = true;
};

/// The loops of edges used by exactly one triangle of `triangles` (vertex indices <
/// `vertex_count`), each walked from its smallest unused edge; where several open
/// edges meet at a vertex the walk takes the first unused one. Deterministic; a
/// closed surface gives none. Loops come longest first (ties by first vertex).
std::vector<MeshBoundaryLoop>
meshBoundaryLoops(const std::vector<MeshTriangle>& triangles, std::size_t vertex_count);

/// The triangles of a range grid (`grid[row * columns + column]`, -1 for an empty
/// cell): each 2 x 2 block of cells gives two triangles split along its shorter
/// diagonal when all four are set, one when three are, and a triangle is dropped
/// when an edge is longer than `max_edge` (cloud units; 0: 4 times the median
/// distance between set neighbours along rows and columns), so depth jumps between
/// surfaces stay open instead of being bridged.
std::vector<MeshTriangle>
rangeGridTriangles(const std::vector<std::int32_t>& grid,
                   std::size_t columns,
                   std::size_t rows,
                   const pcl::PointCloud<pcl::PointNormal>& vertices,
                   double max_edge = 0.0);

/// What assessMeshFill measures with; lengths in AMD of the mesh's vertices.
struct MeshAssessmentParameters {
  /// The AMD in cloud units; 0 estimates it from the vertices (as assessFill does).
  double amd = 0.0;
  /// A sample of a hole's interior is covered when a new point lies within this
  /// distance of it, measured in the hole's plane.
  double coverage_radius = 1.0;
  /// Spacing of the interior samples (a square grid in the hole's plane).
  double sample_step = 0.5;
  /// A new point belongs to a hole when its projection onto the hole's plane falls
  /// inside the loop (or within this of it) and it lies within max(slab, half the
  /// loop's diameter) of that plane.
  double hole_margin = 1.0;
  double slab = 3.0;
  /// A new point farther than this (AMD) from every triangle and not in a hole lies
  /// past an open rim when it lies beside the nearest triangle rather than over it
  /// (its offset from the triangle runs more along the triangle's plane than along
  /// its normal).
  double rim_distance = 2.0;
  /// A new point in no hole but this close to a triangle (AMD) fills a gap of the
  /// vertex sampling on the surface: counted as `on_faces`, not as a false fill.
  double face_distance = 1.0;
  /// The outer rim is the longest loop when it holds at least this share of all open
  /// edges and spans at least `outer_rim_extent` of the mesh's bounding-box diagonal;
  /// every other loop is a hole.
  double outer_rim_edge_share = 0.5;
  double outer_rim_extent = 0.25;
  unsigned threads = 0;
};

/// One boundary loop, measured.
struct LoopAssessment {
  int id = 0;
  /// "hole" or "outer rim".
  std::string kind;
  std::size_t edges = 0;
  bool closed = true;
  /// Largest distance between two loop vertices (AMD) and the loop's PCA plane.
  double diameter = 0.0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  /// Interior samples, those with a new point within coverage_radius, their share
  /// (0 for the outer rim, whose interior is the scan itself).
  std::size_t samples = 0;
  std::size_t covered = 0;
  double coverage = 0.0;
  /// New points assigned to this loop (inside a hole; for the outer rim, none: points
  /// that are not in a hole are false fills).
  std::size_t new_points = 0;
  /// new_points > 0.
  bool filled = false;
};

/// Where one new point lies on the scan's mesh (MeshAssessment::places).
enum class MeshPointPlace : std::uint8_t {
  Hole,      ///< in a hole: inside a boundary loop that is not the outer rim
  Face,      ///< in no hole, near a triangle: a gap of the vertex sampling, on the surface
  FalseFill, ///< neither: off the surface
  PastRim    ///< a false fill outside the scan's footprint, past its open rim
};

/// A fill measured against the scan's own mesh.
struct MeshAssessment {
  double amd = 0.0;
  std::size_t mesh_points = 0;
  std::size_t filled_points = 0;
  std::size_t triangles = 0;
  /// "cavity labels" or "order" (as in Assessment).
  std::string new_points_from;
  std::size_t new_points = 0;
  /// new_points / mesh_points.
  double added_share = 0.0;
  std::vector<LoopAssessment> loops;
  std::size_t holes = 0, holes_filled = 0;
  /// New points in some hole; `on_faces`: in no hole but within face_distance of a
  /// triangle (they fill a gap of the vertex sampling, such as a large triangle of a
  /// decimated mesh, on the surface); all the others are false fills, of which
  /// `past_rim` lie outside the scan's footprint (farther than rim_distance from every
  /// triangle, beside the nearest one; none on a closed mesh, which has no rim).
  /// in_holes + on_faces + false_fill == new_points.
  std::size_t in_holes = 0;
  std::size_t on_faces = 0;
  std::size_t false_fill = 0;
  std::size_t past_rim = 0;
  /// Per new point (the filled cloud's labelled, else past-the-vertices, finite points,
  /// in its order), where it lies (counted above).
  std::vector<MeshPointPlace> places;
  /// Holes' covered samples over their samples.
  double coverage = 0.0;
};

/// The clouds assessMeshFill compares. Pointers are not owned.
struct MeshAssessmentInput {
  /// The mesh's vertices (the fill's input, every vertex finite) and its triangles.
  const pcl::PointCloud<pcl::PointNormal>* vertices = nullptr;
  const std::vector<MeshTriangle>* triangles = nullptr;
  /// The fill's output: the vertices in order, then the new points; its `cavity`
  /// labels when the file had them (else the new points are those past the vertices).
  const pcl::PointCloud<pcl::PointNormal>* filled = nullptr;
  const std::vector<int>* filled_labels = nullptr;
};

/// Measures a fill of a scan's real holes, which have no ground truth, against the
/// scan's mesh: per boundary loop whether it was filled and which share of its
/// interior (sampled in the loop's PCA plane) has a new point within coverage_radius,
/// and the new points in no hole (false fills) and past the open rim. Throws
/// std::invalid_argument for missing inputs or mismatched sizes, std::runtime_error
/// when no AMD can be had.
///
/// \code
/// crass::MeshAssessmentInput in{&vertices, &triangles, &filled, &labels};
/// crass::MeshAssessment m = crass::assessMeshFill(in);
/// for (const crass::LoopAssessment& l : m.loops)
///   std::printf("loop %d (%s): %.0f %% covered\n", l.id, l.kind.c_str(), 100 * l.coverage);
/// \endcode
MeshAssessment
assessMeshFill(const MeshAssessmentInput& input,
               const MeshAssessmentParameters& parameters = MeshAssessmentParameters());

/// One row per loop (at most `max_rows`, the largest first, then a count of the
/// rest) and the totals.
std::string
formatMeshAssessmentTable(const MeshAssessment& m, std::size_t max_rows = 20);

} // namespace crass
