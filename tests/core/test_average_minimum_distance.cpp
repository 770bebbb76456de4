#include <crass/core/average_minimum_distance.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

TEST_CASE("AMD is the mean of the usable distances", "[amd]")
{
  CHECK(crass::averageMinimumDistance({1.0, 2.0, 3.0}) == Approx(2.0));
  CHECK(crass::averageMinimumDistance({0.5}) == Approx(0.5));
  CHECK(crass::averageMinimumDistance({1.0, 1.0, 1.0, 5.0}) == Approx(2.0));
}

TEST_CASE("AMD skips zeros and non-finite values", "[amd]")
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(crass::averageMinimumDistance({0.0, 1.0, 0.0, 3.0, 0.0}) == Approx(2.0));
  CHECK(crass::averageMinimumDistance({nan, 1.0, inf, 3.0, -inf}) == Approx(2.0));
  CHECK(crass::averageMinimumDistance({2.0, nan, 0.0, inf, 4.0, 0.0}) == Approx(3.0));
  const double amd = crass::averageMinimumDistance({nan, 2.0, 4.0});
  CHECK(std::isfinite(amd));
  CHECK(amd == Approx(3.0));
}

TEST_CASE("AMD with nothing usable is zero", "[amd]")
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(crass::averageMinimumDistance({}) == 0.0);
  CHECK(crass::averageMinimumDistance({0.0, 0.0}) == 0.0);
  CHECK(crass::averageMinimumDistance({nan, inf, 0.0}) == 0.0);
}

TEST_CASE("sampleIndices is deterministic for a seed", "[amd]")
{
  const std::vector<std::size_t> a = crass::sampleIndices(1000, 50, 123);
  const std::vector<std::size_t> b = crass::sampleIndices(1000, 50, 123);
  CHECK(a == b);
  const std::vector<std::size_t> c = crass::sampleIndices(1000, 50, 124);
  CHECK(a != c);
  const std::vector<std::size_t> d = crass::sampleIndices(1000, 50, 0);
  CHECK(a != d);

  SECTION("different seeds give different samples")
  {
    std::set<std::vector<std::size_t>> seen;
    for (std::uint64_t seed = 0; seed < 20; ++seed)
      seen.insert(crass::sampleIndices(500, 10, seed));
    CHECK(seen.size() == 20);
  }
}

TEST_CASE("sampleIndices returns distinct sorted indices in range", "[amd]")
{
  for (std::size_t population : {1u, 2u, 10u, 97u, 1000u, 100000u})
    for (std::size_t count : {std::size_t(1), population / 3, population - 1}) {
      if (count == 0 || count >= population)
        continue;
      INFO("population " << population << ", count " << count);
      const std::vector<std::size_t> s = crass::sampleIndices(population, count, 77);
      REQUIRE(s.size() == count);
      CHECK(std::is_sorted(s.begin(), s.end()));
      CHECK(std::adjacent_find(s.begin(), s.end()) == s.end());
      CHECK(s.back() < population);
    }
  CHECK(crass::sampleIndices(100, 0, 5).empty());
}

TEST_CASE("sampleIndices with count >= population returns all", "[amd]")
{
  for (std::size_t extra : {0u, 1u, 50u}) {
    const std::vector<std::size_t> s = crass::sampleIndices(37, 37 + extra, 9);
    REQUIRE(s.size() == 37);
    for (std::size_t k = 0; k < s.size(); ++k)
      CHECK(s[k] == k);
  }
  CHECK(crass::sampleIndices(0, 0, 1).empty());
  CHECK(crass::sampleIndices(0, 5, 1).empty());
}

TEST_CASE("sampleIndices covers the population evenly", "[amd]")
{
  // Over many seeds every index is picked about count / population of the time.
  const std::size_t population = 50, count = 10;
  const int seeds = 5000;
  std::vector<int> hits(population, 0);
  for (int seed = 0; seed < seeds; ++seed)
    for (std::size_t idx : crass::sampleIndices(population, count, std::uint64_t(seed)))
      ++hits[idx];
  const double expected = double(seeds) * count / population; // 1000
  for (std::size_t k = 0; k < population; ++k) {
    INFO("index " << k);
    CHECK(std::abs(hits[k] - expected) < 0.15 * expected);
  }
}
