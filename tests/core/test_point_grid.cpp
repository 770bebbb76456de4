#include <crass/core/point_grid.h>
#include <crass/core/random.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {

using Points = std::vector<Eigen::Vector3f>;

/// Brute force: every point by (squared distance, id), the distance summed x, y, z in
/// float as FLANN does (so that the grid's distances equal a k-d tree's).
std::vector<crass::GridNeighbour>
byDistance(const Points& points, const std::vector<std::int32_t>& ids, const Eigen::Vector3f& q)
{
  std::vector<crass::GridNeighbour> all;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const float dx = points[i].x() - q.x(), dy = points[i].y() - q.y(), dz = points[i].z() - q.z();
    all.push_back({dx * dx + dy * dy + dz * dz, ids[i]});
  }
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) {
    return a.squared_distance < b.squared_distance || (a.squared_distance == b.squared_distance && a.id < b.id);
  });
  return all;
}

std::vector<std::int32_t>
identity(std::size_t n, std::int32_t offset = 0)
{
  std::vector<std::int32_t> ids(n);
  for (std::size_t i = 0; i < n; ++i)
    ids[i] = std::int32_t(i) * 3 + offset; // ids need not be positions
  return ids;
}

/// A sphere of radius 50 sampled by independent uniform points.
Points
randomSphere(std::size_t n, std::uint64_t seed)
{
  crass::SplitMix64 rng(seed);
  Points out;
  while (out.size() < n) {
    const Eigen::Vector3f v(float(rng.uniform() * 2 - 1), float(rng.uniform() * 2 - 1), float(rng.uniform() * 2 - 1));
    if (v.squaredNorm() > 1e-4f && v.squaredNorm() <= 1.0f)
      out.push_back(50.0f * v.normalized());
  }
  return out;
}

/// A square lattice of spacing 1 in z = 0: many equal distances.
Points
lattice(int side)
{
  Points out;
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x)
      out.emplace_back(float(x), float(y), 0.0f);
  return out;
}

/// Points whose spacing falls from 1 to 0.01 along x: a density range of 10^4.
Points
graded(std::size_t n)
{
  crass::SplitMix64 rng(3);
  Points out;
  for (std::size_t i = 0; i < n; ++i) {
    const float t = float(rng.uniform());
    out.emplace_back(100.0f * t * t * t, float(rng.uniform()) * 100.0f, 0.0f);
  }
  return out;
}

void
checkAgainstBruteForce(const Points& points, const crass::PointGrid& grid, const Points& queries)
{
  const std::vector<std::int32_t> ids = identity(points.size(), 7);
  std::vector<crass::GridNeighbour> found;
  for (const Eigen::Vector3f& q : queries) {
    const auto truth = byDistance(points, ids, q);
    for (std::size_t k : {std::size_t(1), std::size_t(6), std::size_t(25), points.size() + 5}) {
      const std::size_t count = grid.nearest(q, k, found);
      REQUIRE(count == std::min(k, points.size()));
      for (std::size_t j = 0; j < count; ++j) {
        REQUIRE(found[j].id == truth[j].id);
        REQUIRE(found[j].squared_distance == truth[j].squared_distance);
      }
    }
    for (double r : {0.5, 1.0, 3.7, 40.0}) {
      grid.within(q, r, found);
      const float limit = float(r * r);
      const auto inside = std::size_t(
          std::count_if(truth.begin(), truth.end(), [&](const auto& t) { return t.squared_distance < limit; }));
      REQUIRE(found.size() == inside);
      for (std::size_t j = 0; j < found.size(); ++j)
        REQUIRE(found[j].id == truth[j].id);
      grid.within(q, r, found, 4);
      REQUIRE(found.size() == std::min<std::size_t>(4, inside));
      for (std::size_t j = 0; j < found.size(); ++j)
        REQUIRE(found[j].id == truth[j].id);
    }
  }
}

} // namespace

TEST_CASE("grid searches equal brute force on a randomly sampled sphere", "[point_grid]")
{
  const Points points = randomSphere(4000, 11);
  crass::PointGrid grid;
  grid.build(points, identity(points.size(), 7));
  CHECK(grid.efficient());
  CHECK(grid.cellCount() > 100);
  Points queries(points.begin(), points.begin() + 60);
  queries.emplace_back(0.0f, 0.0f, 0.0f);       // the centre: every point at ~50
  queries.emplace_back(400.0f, -300.0f, 10.0f); // far outside the grid
  queries.emplace_back(51.0f, 0.0f, 0.0f);
  checkAgainstBruteForce(points, grid, queries);
}

TEST_CASE("grid searches order equal distances by id on a lattice", "[point_grid]")
{
  const Points points = lattice(40);
  crass::PointGrid grid;
  grid.build(points, identity(points.size(), 7));
  Points queries;
  for (int i = 0; i < 30; ++i)
    queries.emplace_back(float(i), float((i * 7) % 40), 0.0f); // on lattice points
  queries.emplace_back(10.5f, 10.5f, 0.0f);                    // four at one distance
  checkAgainstBruteForce(points, grid, queries);
}

TEST_CASE("grid searches stay exact where the density varies by 10^4", "[point_grid]")
{
  const Points points = graded(3000);
  crass::PointGrid grid;
  grid.build(points, identity(points.size(), 7));
  Points queries(points.begin(), points.begin() + 40);
  queries.emplace_back(0.0f, 50.0f, 0.0f);
  queries.emplace_back(99.0f, 50.0f, 5.0f);
  checkAgainstBruteForce(points, grid, queries);
}

TEST_CASE("a grid over two clusters of very different spread says it is no good", "[point_grid]")
{
  crass::SplitMix64 rng(9);
  Points points;
  for (int i = 0; i < 1500; ++i) // 1500 points within 0.001
    points.emplace_back(float(rng.uniform()) * 1e-3f, float(rng.uniform()) * 1e-3f, 0.0f);
  for (int i = 0; i < 1500; ++i) // 1500 points over 100 x 100
    points.emplace_back(float(rng.uniform()) * 100.0f, float(rng.uniform()) * 100.0f, 50.0f);
  crass::PointGrid grid;
  grid.build(points, identity(points.size(), 7));
  CHECK_FALSE(grid.efficient());
  checkAgainstBruteForce(points, grid, Points(points.begin() + 1490, points.begin() + 1510));
}

TEST_CASE("a fixed cell size and degenerate clouds", "[point_grid]")
{
  crass::PointGrid grid;
  std::vector<crass::GridNeighbour> found;
  grid.build({}, {});
  CHECK(grid.nearest(Eigen::Vector3f::Zero(), 5, found) == 0);
  CHECK(grid.within(Eigen::Vector3f::Zero(), 5.0, found) == 0);

  // One point, repeated points, a NaN query.
  const Points same(10, Eigen::Vector3f(1.0f, 2.0f, 3.0f));
  grid.build(same, identity(same.size()));
  CHECK(grid.nearest(Eigen::Vector3f(1.0f, 2.0f, 3.0f), 4, found) == 4);
  CHECK(found[0].id == 0);
  CHECK(found[3].id == 9);
  CHECK(grid.nearest(Eigen::Vector3f(NAN, 0.0f, 0.0f), 4, found) == 0);

  const Points points = randomSphere(1500, 5);
  grid.build(points, identity(points.size(), 7), 0.37f);
  CHECK(grid.cellSize() == 0.37f);
  checkAgainstBruteForce(points, grid, Points(points.begin(), points.begin() + 10));
  grid.build(points, identity(points.size(), 7), 500.0f); // one cell holds everything
  CHECK(grid.cellCount() == 1);
  checkAgainstBruteForce(points, grid, Points(points.begin(), points.begin() + 10));
}

TEST_CASE("the automatic cell holds a few points of an even surface sampling", "[point_grid]")
{
  const Points points = lattice(300); // 90,000 points: the strided estimate is used
  crass::PointGrid grid;
  grid.build(points, identity(points.size()));
  const double occupancy = double(points.size()) / double(grid.cellCount());
  CHECK(occupancy > 0.4 * crass::PointGrid::target_occupancy);
  CHECK(occupancy < 2.5 * crass::PointGrid::target_occupancy);
  CHECK(grid.efficient());
}

TEST_CASE("queries answered cell by cell equal one search per query", "[point_grid]")
{
  // A sphere, queries on it, off it and far away, k from 1 to more than the points.
  const Points points = randomSphere(5000, 21);
  const std::vector<std::int32_t> ids = identity(points.size(), 7);
  crass::PointGrid grid;
  grid.build(points, ids);
  Points queries(points.begin(), points.begin() + 300);
  queries.emplace_back(0.0f, 0.0f, 0.0f);
  queries.emplace_back(300.0f, 0.0f, 0.0f);
  queries.emplace_back(NAN, 0.0f, 0.0f);
  for (int i = 0; i < 50; ++i)
    queries.push_back(points[std::size_t(i) * 7] * 1.03f);
  const crass::PointGrid::QueryGroups groups = grid.group(queries);
  CHECK(groups.order.size() == queries.size() - 1); // the NaN query is left out
  for (std::size_t k : {std::size_t(1), std::size_t(25), std::size_t(6000)}) {
    std::vector<std::int32_t> table(queries.size() * k, -2);
    std::vector<std::uint32_t> counts(queries.size(), 99);
    crass::PointGrid::Scratch scratch;
    for (std::size_t g = 0; g + 1 < groups.start.size(); ++g)
      grid.nearestInGroup(groups, g, queries, k, table.data(), counts.data(), scratch);
    std::vector<crass::GridNeighbour> one;
    for (std::size_t q = 0; q < queries.size(); ++q) {
      if (!queries[q].allFinite())
        continue;
      const auto truth = byDistance(points, ids, queries[q]);
      grid.nearest(queries[q], k, one);
      REQUIRE(counts[q] == one.size());
      for (std::size_t m = 0; m < k; ++m) {
        REQUIRE(table[q * k + m] == (m < one.size() ? one[m].id : -1));
        if (m < one.size())
          REQUIRE(one[m].id == truth[m].id);
      }
    }
    CHECK(counts[302] == 99); // the NaN query's row untouched
  }
}

TEST_CASE("a ring search said to fail does fail, and is said so deep in a hole", "[point_grid]")
{
  // A 60 x 60 lattice with a hole of radius 15 in its middle.
  Points points;
  for (const Eigen::Vector3f& p : lattice(60))
    if ((p - Eigen::Vector3f(30.0f, 30.0f, 0.0f)).norm() > 15.0f)
      points.push_back(p);
  crass::PointGrid grid;
  grid.build(points, identity(points.size()));
  const float cell = grid.cellSize();
  crass::SplitMix64 rng(5);
  std::vector<crass::GridNeighbour> found;
  std::size_t said = 0;
  for (int q = 0; q < 400; ++q) {
    const Eigen::Vector3f query(float(rng.uniform() * 60.0), float(rng.uniform() * 60.0), float(rng.uniform() * 4 - 2));
    const double nearest = std::sqrt(
        double(byDistance(points, identity(points.size()), query).front().squared_distance));
    for (int ring : {0, 1, 2})
      for (double fraction : {1.0, 0.999, 0.5}) {
        // The caller's bound never exceeds the true distance.
        if (!grid.ringSearchFails(query, ring, fraction * nearest))
          continue;
        ++said;
        INFO("query " << query.transpose() << ", ring " << ring << ", nearest " << nearest);
        for (std::size_t k : {std::size_t(1), std::size_t(8)})
          CHECK_FALSE(grid.nearestNear(query, k, found, ring));
      }
  }
  // The middle of the hole is far enough for every ring.
  CHECK(grid.ringSearchFails(Eigen::Vector3f(30.0f, 30.0f, 0.0f), 1, 14.9));
  CHECK(said > 50);
  // Near the points, or with no bound, a ring search may answer.
  CHECK_FALSE(grid.ringSearchFails(points.front() + Eigen::Vector3f(0.3f, 0.0f, 0.0f), 1, 0.3));
  CHECK_FALSE(grid.ringSearchFails(Eigen::Vector3f(30.0f, 30.0f, 0.0f), 1, 0.5 * double(cell)));
  // A grid of one cell is searched whole from any query: nothing to give up.
  crass::PointGrid tiny;
  tiny.build({{0.0f, 0.0f, 0.0f}}, {0}, 1.0f);
  CHECK_FALSE(tiny.ringSearchFails(Eigen::Vector3f(50.0f, 0.0f, 0.0f), 1, 49.0));
  CHECK(tiny.nearestNear(Eigen::Vector3f(50.0f, 0.0f, 0.0f), 1, found, 1));
}
