#include "assessment_common.h"
#include "spatial_hash.h"

#include <crass/assess/assessment_mesh.h>
#include <crass/core/plane_fit.h>
#include <crass/core/point_in_polygon.h>
#include <crass/core/triangle_distance.h>
#include <crass/filters/amd_estimation.h>
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>
#include <crass/filters/threads.h>

#include <pcl/common/point_tests.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <unordered_map>

namespace crass {

namespace {

std::uint64_t
edgeKey(std::uint32_t a, std::uint32_t b)
{
  return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
}

} // namespace

std::vector<MeshBoundaryLoop>
meshBoundaryLoops(const std::vector<MeshTriangle>& triangles, std::size_t vertex_count)
{
  std::unordered_map<std::uint64_t, int> uses;
  uses.reserve(3 * triangles.size());
  for (const MeshTriangle& t : triangles)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[static_cast<std::size_t>(k)], b = t[static_cast<std::size_t>((k + 1) % 3)];
      if (a != b && a < vertex_count && b < vertex_count)
        ++uses[edgeKey(a, b)];
    }
  std::vector<std::uint64_t> open;
  for (const auto& [key, n] : uses)
    if (n == 1)
      open.push_back(key);
  std::sort(open.begin(), open.end());
  // Per vertex, its open edges (indices into `open`), in edge order.
  std::unordered_map<std::uint32_t, std::vector<std::size_t>> at;
  for (std::size_t e = 0; e < open.size(); ++e) {
    at[static_cast<std::uint32_t>(open[e] >> 32)].push_back(e);
    at[static_cast<std::uint32_t>(open[e] & 0xffffffffu)].push_back(e);
  }
  std::vector<bool> used(open.size(), false);
  std::vector<MeshBoundaryLoop> loops;
  for (std::size_t first = 0; first < open.size(); ++first) {
    if (used[first])
      continue;
    used[first] = true;
    MeshBoundaryLoop loop;
    const std::uint32_t start = static_cast<std::uint32_t>(open[first] >> 32);
    std::uint32_t current = static_cast<std::uint32_t>(open[first] & 0xffffffffu);
    loop.vertices.push_back(start);
    while (current != start) {
      loop.vertices.push_back(current);
      std::size_t next = open.size();
      for (std::size_t e : at[current])
        if (!used[e]) {
          next = e;
          break;
        }
      if (next == open.size()) {
        loop.closed = false;
        break;
      }
      used[next] = true;
      const std::uint32_t a = static_cast<std::uint32_t>(open[next] >> 32);
      current = a == current ? static_cast<std::uint32_t>(open[next] & 0xffffffffu) : a;
    }
    loops.push_back(std::move(loop));
  }
  std::stable_sort(loops.begin(), loops.end(), [](const MeshBoundaryLoop& a, const MeshBoundaryLoop& b) {
    return a.vertices.size() > b.vertices.size();
  });
  return loops;
}

std::vector<MeshTriangle>
rangeGridTriangles(const std::vector<std::int32_t>& grid,
                   std::size_t columns,
                   std::size_t rows,
                   const pcl::PointCloud<pcl::PointNormal>& vertices,
                   double max_edge)
{
  if (grid.size() != columns * rows)
    throw std::invalid_argument("a range grid of " + std::to_string(columns) + " x " + std::to_string(rows) +
                                " needs as many cells, not " + std::to_string(grid.size()));
  const auto cell = [&](std::size_t r, std::size_t c) -> std::int32_t {
    const std::int32_t v = grid[r * columns + c];
    return v >= 0 && static_cast<std::size_t>(v) < vertices.size() && pcl::isFinite(vertices[std::size_t(v)]) ? v : -1;
  };
  const auto length = [&](std::int32_t a, std::int32_t b) {
    return (positionOf(vertices[std::size_t(a)]) - positionOf(vertices[std::size_t(b)])).norm();
  };
  if (!(max_edge > 0.0)) {
    std::vector<double> steps;
    for (std::size_t r = 0; r < rows; ++r)
      for (std::size_t c = 0; c < columns; ++c) {
        const std::int32_t v = cell(r, c);
        if (v < 0)
          continue;
        if (c + 1 < columns && cell(r, c + 1) >= 0)
          steps.push_back(length(v, cell(r, c + 1)));
        if (r + 1 < rows && cell(r + 1, c) >= 0)
          steps.push_back(length(v, cell(r + 1, c)));
      }
    if (steps.empty())
      return {};
    std::nth_element(steps.begin(), steps.begin() + std::ptrdiff_t(steps.size() / 2), steps.end());
    max_edge = 4.0 * steps[steps.size() / 2];
  }
  std::vector<MeshTriangle> out;
  const auto add = [&](std::int32_t a, std::int32_t b, std::int32_t c) {
    if (length(a, b) <= max_edge && length(b, c) <= max_edge && length(a, c) <= max_edge)
      out.push_back({std::uint32_t(a), std::uint32_t(b), std::uint32_t(c)});
  };
  for (std::size_t r = 0; r + 1 < rows; ++r)
    for (std::size_t c = 0; c + 1 < columns; ++c) {
      // a b
      // d e
      const std::int32_t a = cell(r, c), b = cell(r, c + 1), d = cell(r + 1, c), e = cell(r + 1, c + 1);
      const int set = (a >= 0) + (b >= 0) + (d >= 0) + (e >= 0);
      if (set == 4) {
        if (length(a, e) <= length(b, d)) {
          add(a, d, e);
          add(a, e, b);
        }
        else {
          add(a, d, b);
          add(b, d, e);
        }
      }
      else if (set == 3) {
        std::int32_t corner[3];
        int k = 0;
        for (std::int32_t v : {a, d, e, b}) // counter-clockwise, like the pairs above
          if (v >= 0)
            corner[k++] = v;
        add(corner[0], corner[1], corner[2]);
      }
    }
  return out;
}

namespace {

using Cloud = pcl::PointCloud<pcl::PointNormal>;

/// A loop in its PCA plane: the 2D polygon and what it takes to test a point.
struct LoopPlane {
  Plane plane;
  Eigen::Matrix2Xd polygon;
  Eigen::Vector2d low, high;
  double diameter = 0.0; // cloud units

  Eigen::Vector2d
  project(const Eigen::Vector3d& p) const
  {
    const Eigen::Vector3d d = p - plane.centroid;
    return Eigen::Vector2d(d.dot(plane.axes.col(0)), d.dot(plane.axes.col(1)));
  }

  double
  height(const Eigen::Vector3d& p) const
  {
    return (p - plane.centroid).dot(plane.normal());
  }
};

LoopPlane
loopPlane(const Cloud& vertices, const MeshBoundaryLoop& loop)
{
  LoopPlane l;
  Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(loop.vertices.size()));
  for (std::size_t k = 0; k < loop.vertices.size(); ++k)
    m.col(static_cast<Eigen::Index>(k)) = positionOf(vertices[loop.vertices[k]]);
  l.plane = fitPlane(m);
  l.polygon.resize(2, m.cols());
  for (Eigen::Index k = 0; k < m.cols(); ++k)
    l.polygon.col(k) = l.project(m.col(k));
  l.low = l.polygon.rowwise().minCoeff();
  l.high = l.polygon.rowwise().maxCoeff();
  for (Eigen::Index i = 0; i < m.cols(); ++i)
    for (Eigen::Index j = i + 1; j < m.cols(); ++j)
      l.diameter = std::max(l.diameter, (m.col(i) - m.col(j)).norm());
  return l;
}

} // namespace

MeshAssessment
assessMeshFill(const MeshAssessmentInput& input, const MeshAssessmentParameters& parameters)
{
  if (!input.vertices || !input.triangles || !input.filled)
    throw std::invalid_argument("assessMeshFill needs the mesh's vertices and triangles and the filled cloud");
  const Cloud& vertices = *input.vertices;
  const Cloud& filled = *input.filled;
  const bool labelled = input.filled_labels && input.filled_labels->size() == filled.size() && !filled.empty();
  if (input.filled_labels && !input.filled_labels->empty() && !labelled)
    throw std::invalid_argument("the filled cloud has " + std::to_string(filled.size()) + " points but " +
                                std::to_string(input.filled_labels->size()) + " cavity labels");
  for (const MeshTriangle& t : *input.triangles)
    for (std::uint32_t v : t)
      if (v >= vertices.size())
        throw std::invalid_argument("a triangle names vertex " + std::to_string(v) + " of " +
                                    std::to_string(vertices.size()));
  const int threads = resolveThreads(parameters.threads);

  MeshAssessment m;
  m.mesh_points = vertices.size();
  m.filled_points = filled.size();
  m.triangles = input.triangles->size();
  m.new_points_from = labelled ? "cavity labels" : "order";
  const pcl::Indices finite = finiteIndices(vertices);
  if (finite.size() < 3)
    throw std::runtime_error("the mesh has " + std::to_string(finite.size()) + " finite vertices");
  const detail::MeshDistance faceDistance(vertices, *input.triangles, finite);
  const pcl::search::Search<pcl::PointNormal>& search = faceDistance.search();
  double amd = parameters.amd;
  if (!(amd > 0.0))
    amd = estimateAmd(vertices, finite, search);
  if (!(amd > 0.0))
    throw std::runtime_error("cannot estimate the AMD of the mesh's vertices");
  m.amd = amd;

  std::vector<Eigen::Vector3d> fresh;
  for (std::size_t i = 0; i < filled.size(); ++i)
    if ((labelled ? (*input.filled_labels)[i] >= 0 : i >= vertices.size()) && pcl::isFinite(filled[i]))
      fresh.push_back(positionOf(filled[i]));
  m.new_points = fresh.size();
  m.added_share = vertices.empty() ? 0.0 : double(fresh.size()) / double(vertices.size());

  // Loops, their planes, and which one is the outer rim.
  const std::vector<MeshBoundaryLoop> loops = meshBoundaryLoops(*input.triangles, vertices.size());
  std::vector<LoopPlane> planes;
  std::size_t open_edges = 0;
  for (const MeshBoundaryLoop& loop : loops) {
    planes.push_back(loopPlane(vertices, loop));
    open_edges += loop.vertices.size();
  }
  Eigen::Vector3d low = Eigen::Vector3d::Constant(1e300), high = -low;
  for (pcl::index_t i : finite) {
    low = low.cwiseMin(positionOf(vertices[std::size_t(i)]));
    high = high.cwiseMax(positionOf(vertices[std::size_t(i)]));
  }
  const double extent = (high - low).norm();
  const bool has_outer = !loops.empty() &&
                         double(loops[0].vertices.size()) >= parameters.outer_rim_edge_share * double(open_edges) &&
                         planes[0].diameter >= parameters.outer_rim_extent * extent;
  for (std::size_t k = 0; k < loops.size(); ++k) {
    LoopAssessment l;
    l.id = static_cast<int>(k);
    l.kind = has_outer && k == 0 ? "outer rim" : "hole";
    l.edges = loops[k].vertices.size();
    l.closed = loops[k].closed;
    l.diameter = planes[k].diameter / amd;
    l.centroid = planes[k].plane.centroid;
    l.normal = planes[k].plane.normal();
    m.loops.push_back(l);
  }

  // Each new point: the first hole it lies in, else on a face (a gap of the vertex
  // sampling filled on the surface), else a false fill (maybe past the rim).
  const double margin = parameters.hole_margin * amd;
  const double on_face = parameters.face_distance * amd;
  std::vector<int> hole_of(fresh.size(), -1);
  std::vector<char> past(fresh.size(), 0), face(fresh.size(), 0);
  ParallelErrors errors;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 64)
  for (std::ptrdiff_t s = 0; s < static_cast<std::ptrdiff_t>(fresh.size()); ++s) {
    errors.run([&] {
      const Eigen::Vector3d& p = fresh[std::size_t(s)];
      for (std::size_t k = 0; k < loops.size() && hole_of[std::size_t(s)] < 0; ++k) {
        if (m.loops[k].kind != "hole")
          continue;
        const LoopPlane& l = planes[k];
        if ((p - l.plane.centroid).norm() > 0.5 * l.diameter + std::max(parameters.slab * amd, 0.5 * l.diameter))
          continue;
        if (std::abs(l.height(p)) > std::max(parameters.slab * amd, 0.5 * l.diameter))
          continue;
        const Eigen::Vector2d q = l.project(p);
        if ((q.array() < l.low.array() - margin).any() || (q.array() > l.high.array() + margin).any())
          continue;
        if (pointInPolygon(l.polygon, q, margin))
          hole_of[std::size_t(s)] = static_cast<int>(k);
      }
      if (hole_of[std::size_t(s)] >= 0)
        return;
      const detail::MeshDistance::Result nearest = faceDistance(p);
      face[std::size_t(s)] = nearest.distance <= on_face;
      // A closed mesh has no open rim to pass: its false fills are off the surface.
      // Past an open rim: far from the faces and beside the nearest one, not over it
      // (measured against the faces, not the vertices: a mesh's vertices may stand
      // several AMD of a denser sampling of it apart).
      if (!face[std::size_t(s)] && !loops.empty())
        past[std::size_t(s)] = nearest.distance > parameters.rim_distance * amd && nearest.beside();
    });
  }
  errors.rethrow();
  m.places.resize(fresh.size());
  for (std::size_t s = 0; s < fresh.size(); ++s) {
    if (hole_of[s] >= 0) {
      ++m.in_holes;
      ++m.loops[std::size_t(hole_of[s])].new_points;
      m.places[s] = MeshPointPlace::Hole;
    }
    else if (face[s]) {
      ++m.on_faces;
      m.places[s] = MeshPointPlace::Face;
    }
    else {
      ++m.false_fill;
      m.past_rim += past[s] != 0;
      m.places[s] = past[s] != 0 ? MeshPointPlace::PastRim : MeshPointPlace::FalseFill;
    }
  }

  // Coverage of each hole's interior, in its plane, by the points assigned to it.
  std::vector<std::vector<Eigen::Vector3d>> projected(loops.size());
  for (std::size_t s = 0; s < fresh.size(); ++s)
    if (hole_of[s] >= 0) {
      const LoopPlane& l = planes[std::size_t(hole_of[s])];
      const Eigen::Vector2d q = l.project(fresh[s]);
      projected[std::size_t(hole_of[s])].emplace_back(q.x(), q.y(), 0.0);
    }
  const double step = parameters.sample_step * amd;
  const double radius = parameters.coverage_radius * amd;
  std::size_t samples = 0, covered = 0;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1) reduction(+ : samples, covered)
  for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(loops.size()); ++k) {
    LoopAssessment& l = m.loops[std::size_t(k)];
    const LoopPlane& plane = planes[std::size_t(k)];
    l.filled = l.new_points > 0;
    if (l.kind != "hole" || !loops[std::size_t(k)].closed)
      continue;
    detail::SpatialHash hash(radius, projected[std::size_t(k)].size());
    hash.build(projected[std::size_t(k)]);
    for (double y = plane.low.y() + 0.5 * step; y < plane.high.y(); y += step)
      for (double x = plane.low.x() + 0.5 * step; x < plane.high.x(); x += step) {
        const Eigen::Vector2d q(x, y);
        if (!pointInPolygon(plane.polygon, q, 0.0))
          continue;
        ++l.samples;
        bool hit = false;
        hash.forNearBuilt(Eigen::Vector3d(x, y, 0.0), [&](int, const Eigen::Vector3d& p) {
          hit = hit || (p.head<2>() - q).squaredNorm() <= radius * radius;
        });
        l.covered += hit;
      }
    l.coverage = l.samples ? double(l.covered) / double(l.samples) : 0.0;
    samples += l.samples;
    covered += l.covered;
  }
  for (const LoopAssessment& l : m.loops)
    if (l.kind == "hole") {
      ++m.holes;
      m.holes_filled += l.filled;
    }
  m.coverage = samples ? double(covered) / double(samples) : 0.0;
  return m;
}

std::string
formatMeshAssessmentTable(const MeshAssessment& m, std::size_t max_rows)
{
  std::string out;
  char line[300];
  std::snprintf(line, sizeof line, "%-6s %-9s %6s %9s %8s %8s %7s %7s\n", "loop", "kind", "edges", "diam(AMD)",
                "samples", "cover%", "new", "filled");
  out += line;
  for (std::size_t k = 0; k < m.loops.size() && k < max_rows; ++k) {
    const LoopAssessment& l = m.loops[k];
    std::snprintf(line, sizeof line, "%-6d %-9s %6zu %9.1f %8zu %8.1f %7zu %7s\n", l.id, l.kind.c_str(), l.edges,
                  l.diameter, l.samples, 100.0 * l.coverage, l.new_points, l.filled ? "yes" : "no");
    out += line;
  }
  if (m.loops.size() > max_rows) {
    std::size_t filled = 0;
    for (std::size_t k = max_rows; k < m.loops.size(); ++k)
      filled += m.loops[k].filled;
    std::snprintf(line, sizeof line, "... %zu smaller loops, %zu of them filled\n", m.loops.size() - max_rows, filled);
    out += line;
  }
  std::snprintf(line, sizeof line,
                "holes %zu, filled %zu, coverage %.1f %%; new points %zu (%.2f %% of %zu): in holes %zu, on faces "
                "%zu, false fills %zu, past the open rim %zu\n",
                m.holes, m.holes_filled, 100.0 * m.coverage, m.new_points, 100.0 * m.added_share, m.mesh_points,
                m.in_holes, m.on_faces, m.false_fill, m.past_rim);
  out += line;
  return out;
}

} // namespace crass
