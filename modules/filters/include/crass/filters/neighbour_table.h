#pragma once

#include <crass/filters/grid_search.h>
#include <crass/filters/point_access.h>
#include <crass/filters/threads.h>

#include <pcl/common/point_tests.h>
#include <pcl/point_cloud.h>
#include <pcl/search/search.h>

#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

namespace crass {

/// The k nearest other points of each of a list of query points, row by row: the
/// neighbour pass that the rim test, normal estimation and loop work share.
struct NeighbourTable {
  std::size_t k = 0;
  pcl::Indices queries;                ///< the points the rows belong to, in row order
  std::vector<pcl::index_t> index;     ///< row q: index[q * k ...], -1 pads short rows
  std::vector<std::uint32_t> count;    ///< neighbours found for query q
  std::vector<float> squared_distance; ///< like `index`, when asked for (else empty)

  const pcl::index_t*
  row(std::size_t q) const
  {
    return index.data() + q * k;
  }

  const float*
  distanceRow(std::size_t q) const
  {
    return squared_distance.data() + q * k;
  }
};

/// The `k` nearest points of `search` to each of `queries` (indices into `cloud`),
/// the query point itself left out, nearest first. With a `GridSearch` over `cloud` the
/// queries are answered cell by cell (several times faster than one search per point);
/// any other search is asked point by point. Non-finite query points get empty rows.
/// The table does not depend on `threads`. `with_distances` also keeps the squared
/// distances (as the search computed them, in float).
template <typename PointT>
NeighbourTable
nearestNeighbourTable(const pcl::PointCloud<PointT>& cloud,
                      const pcl::Indices& queries,
                      const pcl::search::Search<PointT>& search,
                      std::size_t k,
                      int threads,
                      bool with_distances = false)
{
  NeighbourTable table;
  table.k = k;
  table.queries = queries;
  table.index.assign(queries.size() * k, -1);
  table.count.assign(queries.size(), 0);
  if (with_distances)
    table.squared_distance.assign(queries.size() * k, std::numeric_limits<float>::quiet_NaN());
  if (k == 0 || queries.empty())
    return table;
  // Ask for one more: the query point is its own nearest when the search holds it.
  const std::size_t asked = k + 1;
  const auto keep = [&](std::size_t q, const pcl::index_t* found, const float* d2, std::size_t n) {
    const pcl::index_t self = queries[q];
    std::size_t m = 0;
    for (std::size_t j = 0; j < n && m < k; ++j)
      if (found[j] != self) {
        if (with_distances)
          table.squared_distance[q * k + m] = d2[j];
        table.index[q * k + m++] = found[j];
      }
    table.count[q] = static_cast<std::uint32_t>(m);
  };
  ParallelErrors errors;
  const auto* grid = dynamic_cast<const GridSearch<PointT>*>(&search);
  if (grid && grid->getInputCloud().get() == &cloud) {
    std::vector<Eigen::Vector3f> positions(queries.size());
    for (std::size_t q = 0; q < queries.size(); ++q)
      positions[q] = cloud[ix(queries[q])].getVector3fMap();
    const PointGrid::QueryGroups groups = grid->grid().group(positions);
    static_assert(std::is_same_v<pcl::index_t, std::int32_t>, "PointGrid ids are 32 bits");
    // The grid writes k + 1 per row into the table's own arrays, compacted in place
    // below (row q moves down to q * k), so the table is never held twice.
    table.index.assign(queries.size() * asked, -1);
    if (with_distances)
      table.squared_distance.assign(queries.size() * asked, std::numeric_limits<float>::quiet_NaN());
    const auto group_count = static_cast<std::ptrdiff_t>(groups.cell.size());
#pragma omp parallel num_threads(threads)
    {
      PointGrid::Scratch scratch;
#pragma omp for schedule(dynamic, 256)
      for (std::ptrdiff_t g = 0; g < group_count; ++g)
        errors.run([&] {
          grid->grid().nearestInGroup(groups, ix(g), positions, asked, table.index.data(), table.count.data(), scratch,
                                      with_distances ? table.squared_distance.data() : nullptr);
        });
    }
    errors.rethrow();
    // Forward and in place: the write position q * k + m never passes the read
    // position q * (k + 1) + j.
    for (std::size_t q = 0; q < queries.size(); ++q) {
      const pcl::index_t self = queries[q];
      const std::size_t found = table.count[q];
      std::size_t m = 0;
      for (std::size_t j = 0; j < found && m < k; ++j) {
        const pcl::index_t id = table.index[q * asked + j];
        if (id == self)
          continue;
        if (with_distances)
          table.squared_distance[q * k + m] = table.squared_distance[q * asked + j];
        table.index[q * k + m++] = id;
      }
      for (std::size_t j = m; j < k; ++j) {
        table.index[q * k + j] = -1;
        if (with_distances)
          table.squared_distance[q * k + j] = std::numeric_limits<float>::quiet_NaN();
      }
      table.count[q] = static_cast<std::uint32_t>(m);
    }
    table.index.resize(queries.size() * k);
    if (with_distances) {
      table.squared_distance.resize(queries.size() * k);
    }
    return table;
  }
  const auto n = static_cast<std::ptrdiff_t>(queries.size());
#pragma omp parallel num_threads(threads)
  {
    pcl::Indices nn;
    std::vector<float> d2;
#pragma omp for schedule(dynamic, 1024)
    for (std::ptrdiff_t q = 0; q < n; ++q)
      errors.run([&] {
        const PointT& p = cloud[ix(queries[ix(q)])];
        if (!pcl::isXYZFinite(p))
          return;
        search.nearestKSearch(p, static_cast<int>(asked), nn, d2);
        keep(ix(q), nn.data(), d2.data(), nn.size());
      });
  }
  errors.rethrow();
  return table;
}

} // namespace crass
