#include "samplings.h"

#include <crass/filters/neighbour_table.h>
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>

#include <pcl/search/kdtree.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <set>

namespace {

using Cloud = pcl::PointCloud<pcl::PointNormal>;

/// The neighbours must be the same set as the tree's up to ties, so compare the
/// distances one by one and the index sets below the largest distance.
void
checkSameNeighbours(const pcl::Indices& a,
                    const std::vector<float>& da,
                    const pcl::Indices& b,
                    const std::vector<float>& db)
{
  REQUIRE(a.size() == b.size());
  for (std::size_t j = 0; j < a.size(); ++j)
    REQUIRE(da[j] == db[j]); // summed as FLANN sums them: equal to the last bit
  if (a.empty())
    return;
  const float last = std::min(da.back(), db.back());
  std::set<pcl::index_t> sa, sb;
  for (std::size_t j = 0; j < a.size(); ++j) {
    if (da[j] < last * (1.0f - 1e-5f))
      sa.insert(a[j]);
    if (db[j] < last * (1.0f - 1e-5f))
      sb.insert(b[j]);
  }
  REQUIRE(sa == sb);
}

} // namespace

TEST_CASE("GridSearch answers as PCL's k-d tree does, near and far from the points", "[grid_search]")
{
  using crass::test::Sampling;
  for (Sampling sampling : {Sampling::Random, Sampling::ScanLines, Sampling::Noisy}) {
    INFO(crass::test::toString(sampling));
    // A plane with a hole of radius 12: queries in its middle are far from every point.
    const Cloud::Ptr cloud = crass::test::samplePlane(sampling, 60.0, 50.0, {{{30.0, 25.0}, 12.0}});
    crass::GridSearch<pcl::PointNormal> grid;
    grid.setInputCloud(cloud);
    CHECK(grid.grid().efficient());
    pcl::search::KdTree<pcl::PointNormal> tree(true);
    tree.setInputCloud(cloud);
    pcl::Indices gi, ti;
    std::vector<float> gd, td;
    std::vector<pcl::PointNormal> queries(cloud->begin(), cloud->begin() + 200);
    for (int i = 0; i < 20; ++i) {
      pcl::PointNormal q = (*cloud)[0];
      q.x = 30.0f + 0.5f * float(i % 5);
      q.y = 25.0f + 0.5f * float(i / 5);
      q.z = float(i % 3) - 1.0f;
      queries.push_back(q);
    }
    std::size_t shortcuts = 0; // queries the bound sends straight to the tree
    for (const pcl::PointNormal& q : queries) {
      for (int k : {1, 2, 12, 25}) {
        CHECK(grid.nearestKSearch(q, k, gi, gd) == tree.nearestKSearch(q, k, ti, td));
        checkSameNeighbours(gi, gd, ti, td);
        // Told a lower bound on the distance (deep in the hole: straight to the tree),
        // the same answer, index for index.
        const double bound = std::sqrt(double(gd.front()));
        if (grid.grid().ringSearchFails(q.getVector3fMap(), 1, 0.999 * bound))
          ++shortcuts;
        for (double at_least : {0.0, 0.5 * bound, 0.999 * bound}) {
          pcl::Indices bi;
          std::vector<float> bd;
          REQUIRE(grid.nearestKSearchBeyond(q, k, at_least, bi, bd) == int(gi.size()));
          CHECK(bi == gi);
          CHECK(bd == gd);
        }
      }
      for (double r : {0.9, 2.5, 14.0}) {
        grid.radiusSearch(q, r, gi, gd);
        tree.radiusSearch(q, r, ti, td);
        checkSameNeighbours(gi, gd, ti, td);
        for (std::size_t j = 1; j < gd.size(); ++j)
          REQUIRE(gd[j - 1] <= gd[j]); // sorted
        grid.radiusSearch(q, r, gi, gd, 5);
        CHECK(gi.size() == std::min<std::size_t>(5, ti.size()));
      }
    }
    CHECK(shortcuts > 0); // the middle of the hole
  }
}

TEST_CASE("makeSearch builds a grid for an even scan and a k-d tree for clustered points", "[grid_search]")
{
  const Cloud::Ptr plane = crass::test::samplePlane(crass::test::Sampling::Poisson, 80.0, 80.0, {});
  const auto even = crass::makeSearch<pcl::PointNormal>(plane, crass::finiteIndices(*plane));
  CHECK(dynamic_cast<crass::GridSearch<pcl::PointNormal>*>(even.get()) != nullptr);

  Cloud::Ptr clustered(new Cloud);
  crass::SplitMix64 rng(4);
  for (int i = 0; i < 4000; ++i) {
    pcl::PointNormal p = (*plane)[0];
    const float spread = i < 2000 ? 1e-3f : 100.0f;
    p.x = float(rng.uniform()) * spread;
    p.y = float(rng.uniform()) * spread;
    p.z = i < 2000 ? 0.0f : 30.0f;
    clustered->push_back(p);
  }
  const auto lumpy = crass::makeSearch<pcl::PointNormal>(clustered, crass::finiteIndices(*clustered));
  CHECK(dynamic_cast<crass::GridSearch<pcl::PointNormal>*>(lumpy.get()) == nullptr);
}

TEST_CASE("the neighbour table is the same from a grid and from a tree, on any thread count", "[grid_search]")
{
  // Independent uniform points: no two distances tie, so the tables must match exactly.
  const Cloud::Ptr cloud = crass::test::samplePlane(crass::test::Sampling::Random, 70.0, 60.0, {{{20.0, 20.0}, 6.0}});
  pcl::Indices queries = crass::finiteIndices(*cloud);
  queries.resize(queries.size() / 2); // a subset, as a filter's indices may be
  auto grid = std::make_shared<crass::GridSearch<pcl::PointNormal>>();
  grid->setInputCloud(cloud);
  pcl::search::KdTree<pcl::PointNormal> tree(true);
  tree.setInputCloud(cloud);
  const crass::NeighbourTable a = crass::nearestNeighbourTable(*cloud, queries, *grid, 24, 1);
  const crass::NeighbourTable b = crass::nearestNeighbourTable(*cloud, queries, *grid, 24, 2);
  const crass::NeighbourTable c = crass::nearestNeighbourTable(*cloud, queries, tree, 24, 2);
  CHECK(a.index == b.index);
  CHECK(a.count == b.count);
  CHECK(a.index == c.index);
  CHECK(a.count == c.count);
  for (std::size_t q = 0; q < queries.size(); ++q) {
    REQUIRE(a.count[q] == 24);
    for (std::size_t m = 0; m < 24; ++m)
      REQUIRE(a.row(q)[m] != queries[q]); // the query point itself is left out
  }
}
