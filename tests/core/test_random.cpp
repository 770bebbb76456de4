#include <crass/core/random.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

TEST_CASE("SplitMix64 is deterministic for a seed", "[random]")
{
  crass::SplitMix64 a(2024), b(2024), c(2025);
  std::vector<std::uint64_t> from_a, from_c;
  for (int k = 0; k < 100; ++k) {
    const std::uint64_t x = a.next();
    CHECK(x == b.next());
    from_a.push_back(x);
    from_c.push_back(c.next());
  }
  CHECK(from_a != from_c);
  // No repeats in a short run.
  CHECK(std::set<std::uint64_t>(from_a.begin(), from_a.end()).size() == from_a.size());
}

TEST_CASE("SplitMix64 matches the reference sequence", "[random]")
{
  // The first outputs of the published SplitMix64 (Steele, Lea and Flood 2014;
  // Vigna's splitmix64.c) for seed 0.
  crass::SplitMix64 g(0);
  CHECK(g.next() == 0xE220A8397B1DCDAFULL);
  CHECK(g.next() == 0x6E789E6AA1B965F4ULL);
  CHECK(g.next() == 0x06C45D188009454FULL);
}

TEST_CASE("SplitMix64 uniform() lies in 0 <= u < 1 with mean 1/2", "[random]")
{
  crass::SplitMix64 g(7);
  const int n = 100000;
  double sum = 0.0, sum_sq = 0.0;
  int low = 0;
  double smallest = 1.0, largest = 0.0;
  for (int k = 0; k < n; ++k) {
    const double u = g.uniform();
    smallest = std::min(smallest, u);
    largest = std::max(largest, u);
    sum += u;
    sum_sq += u * u;
    low += u < 0.25;
  }
  CHECK(smallest >= 0.0);
  CHECK(largest < 1.0);
  CHECK(smallest < 1e-3);
  CHECK(largest > 1.0 - 1e-3);
  CHECK(sum / n == Approx(0.5).margin(0.01));
  CHECK(sum_sq / n - (sum / n) * (sum / n) == Approx(1.0 / 12.0).margin(0.005));
  CHECK(double(low) / n == Approx(0.25).margin(0.01));
}

TEST_CASE("SplitMix64 below(n) lies in 0 <= x < n and hits every value", "[random]")
{
  crass::SplitMix64 g(99);
  for (std::size_t n : {std::size_t(1), std::size_t(2), std::size_t(7), std::size_t(1000)}) {
    INFO("n = " << n);
    std::vector<int> hits(n, 0);
    std::size_t out_of_range = 0;
    for (std::size_t k = 0; k < 50 * n + 100; ++k) {
      const std::size_t x = g.below(n);
      if (x < n)
        ++hits[x];
      else
        ++out_of_range;
    }
    CHECK(out_of_range == 0);
    for (std::size_t v = 0; v < n; ++v)
      CHECK(hits[v] > 0);
  }
}
