#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <utility>
#include <vector>

namespace crass {

/// One neighbour found by PointGrid: squared distance and the id given at build time.
struct GridNeighbour {
  float squared_distance;
  std::int32_t id;
};

/// Exact nearest-neighbour and radius searches over a uniform grid of cubic cells.
///
/// Built for surface scans, whose points are spread evenly over a 2-manifold: there a
/// cell of a few point spacings holds a handful of points and a k-nearest query looks
/// at the 27 cells around its own, a fraction of what a k-d tree descent costs. The
/// answers are exact for any cloud (rings of cells are added until no unvisited cell
/// can hold a closer point) and deterministic: neighbours are ordered by (squared
/// distance, id), so ties never depend on the build or the thread count. Distances are
/// computed in float from float positions, as FLANN does.
///
/// The cell size is chosen at build time so that an occupied cell holds about
/// `target_occupancy` points; `efficient()` says whether the sampling suits a grid at
/// all (it does not when the density varies by orders of magnitude or the extent
/// does not fit the cell keys).
///
/// \code
/// crass::PointGrid grid;
/// grid.build(positions, ids);                  // std::vector<Eigen::Vector3f>, ids
/// std::vector<crass::GridNeighbour> nn;
/// grid.nearest(q, 25, nn);                     // the 25 nearest, by distance then id
/// grid.within(q, 2.5, nn);                     // every point within 2.5, sorted
/// \endcode
class PointGrid {
public:
  /// Builds the grid over `positions` (all finite) with the ids (>= 0) to report for them.
  /// `cell_size` > 0 fixes the cell edge; 0 chooses it from the points.
  void
  build(const std::vector<Eigen::Vector3f>& positions, const std::vector<std::int32_t>& ids, float cell_size = 0.0f);

  /// The `k` nearest points to `query` (fewer when the grid holds fewer), ascending by
  /// (squared distance, id). Returns their count.
  std::size_t
  nearest(const Eigen::Vector3f& query, std::size_t k, std::vector<GridNeighbour>& out) const;

  /// `nearest` limited to the cells within Chebyshev distance `max_ring` of the
  /// query's cell: false (and `out` unspecified) when the k nearest may lie beyond
  /// them, as for a query in the middle of a hole. Rings cost their cube of cells, so
  /// a caller with a k-d tree at hand asks it instead for such queries.
  bool
  nearestNear(const Eigen::Vector3f& query, std::size_t k, std::vector<GridNeighbour>& out, int max_ring) const;

  /// Every point strictly within `radius` of `query` (squared distance below radius^2
  /// in float, as FLANN counts), ascending by (squared distance, id); only the
  /// `max_count` nearest when it is > 0.
  std::size_t
  within(const Eigen::Vector3f& query, double radius, std::vector<GridNeighbour>& out, std::size_t max_count = 0) const;

  /// Queries grouped by the grid cell they fall in, for `nearestInGroup`.
  struct QueryGroups {
    std::vector<std::uint32_t> order; ///< query numbers, group by group
    std::vector<std::uint32_t> start; ///< group g holds order[start[g] .. start[g + 1])
    std::vector<Eigen::Array3i> cell; ///< the cell of group g
  };

  /// Groups `queries` by cell (in cell order, queries in input order within a cell).
  QueryGroups
  group(const std::vector<Eigen::Vector3f>& queries) const;

  /// Reusable memory of `nearestInGroup`, one per thread.
  struct Scratch {
    std::vector<float> x, y, z, d2; // the gathered points, one array per coordinate
    std::vector<std::int32_t> ids;
    std::vector<std::uint64_t> keys; // (squared distance bits, id): orders as `nearest`
    std::vector<GridNeighbour> found;
  };

  /// The `k` nearest points of every query of group `g`, as `nearest` gives them,
  /// written to `ids[q * k ...]` (-1 pads short lists) with the count in `counts[q]`
  /// for each query number q of the group, and their squared distances to
  /// `squared_distances[q * k ...]` when it is not null. The points around the group's cell are
  /// gathered once for all its queries; a query whose k nearest may lie beyond them
  /// falls back to `nearest`. Groups are independent: run them on several threads.
  /// Queries should lie on or near the sampled surface (every point of a cloud, say):
  /// one far from every point makes `nearest` walk rings of empty cells.
  void
  nearestInGroup(const QueryGroups& groups,
                 std::size_t g,
                 const std::vector<Eigen::Vector3f>& queries,
                 std::size_t k,
                 std::int32_t* ids,
                 std::uint32_t* counts,
                 Scratch& scratch,
                 float* squared_distances = nullptr) const;

  std::size_t
  size() const
  {
    return positions_.size();
  }

  float
  cellSize() const
  {
    return cell_;
  }

  std::size_t
  cellCount() const
  {
    return cell_start_.empty() ? 0 : cell_start_.size() - 1;
  }

  /// True when searches over this grid are cheap: the mean number of points a query
  /// point shares its cell with stays within a few times the target occupancy, and
  /// every coordinate fit the cell keys.
  bool
  efficient() const
  {
    return efficient_;
  }

  /// True when `nearestNear(query, k, out, ring)` is sure to give up (return false)
  /// for any k > 0 given that no point lies closer to `query` than `at_least`: the
  /// grid has cells past those rings, and no point can lie within the rings' clearance.
  bool
  ringSearchFails(const Eigen::Vector3f& query, int ring, double at_least) const;

  /// Points per occupied cell the automatic cell size aims at.
  static constexpr float target_occupancy = 6.0f;

private:
  using Cell = Eigen::Array3i;

  Cell
  cellOf(const Eigen::Vector3f& p) const;

  /// Index of the cell's slot range in cell_start_, or -1 when it holds no point.
  std::int64_t
  findCell(const Cell& c) const;

  /// Appends the points of cell `c` within squared distance `limit` of `query`.
  void
  gather(const Cell& c, const Eigen::Vector3f& query, float limit, std::vector<GridNeighbour>& out) const;

  /// Appends the points of the cells (x, y, z_lo .. z_hi) within squared distance
  /// `limit` of `query`: one run of consecutive cells in key order.
  void
  gatherRun(int x,
            int y,
            int z_lo,
            int z_hi,
            const Eigen::Vector3f& query,
            float limit,
            std::vector<GridNeighbour>& out) const;

  /// Distance from `query` to the nearest point outside the block of cells within
  /// Chebyshev distance `ring` of `centre`.
  float
  clearance(const Eigen::Vector3f& query, const Cell& centre, int ring) const;

  float cell_ = 1.0f;
  Eigen::Vector3f origin_ = Eigen::Vector3f::Zero();
  Cell extent_ = Cell::Zero(); // cells per axis
  bool efficient_ = false;
  std::vector<Eigen::Vector3f> positions_; // in cell order
  std::vector<std::int32_t> ids_;          // in cell order
  std::vector<std::uint64_t> cell_key_;    // sorted
  std::vector<std::uint32_t> cell_start_;  // cell c holds [cell_start_[c], cell_start_[c + 1])
  std::vector<std::uint64_t> slot_key_;    // open-addressing table: key + 1, 0 = empty
  std::vector<std::uint32_t> slot_cell_;
  std::uint64_t slot_mask_ = 0;
};

} // namespace crass
