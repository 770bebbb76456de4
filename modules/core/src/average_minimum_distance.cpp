#include <crass/core/average_minimum_distance.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace crass {

double
averageMinimumDistance(const std::vector<double>& nearest_distances)
{
  double sum = 0.0;
  std::size_t used = 0;
  for (double d : nearest_distances)
    if (std::isfinite(d) && d > 0.0) {
      sum += d;
      ++used;
    }
  return used == 0 ? 0.0 : sum / double(used);
}

namespace {
// SplitMix64: a tiny generator whose output is fixed by its definition, unlike the
// standard distributions, so a seed picks the same sample everywhere.
std::uint64_t
splitMix64(std::uint64_t& state)
{
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}
} // namespace

std::vector<std::size_t>
sampleIndices(std::size_t population, std::size_t count, std::uint64_t seed)
{
  std::vector<std::size_t> all(population);
  std::iota(all.begin(), all.end(), std::size_t{0});
  if (count >= population)
    return all;
  // Partial Fisher-Yates: the first `count` slots end up a uniform sample.
  std::uint64_t state = seed;
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t pick = k + static_cast<std::size_t>(splitMix64(state) % (population - k));
    std::swap(all[k], all[pick]);
  }
  all.resize(count);
  std::sort(all.begin(), all.end());
  return all;
}

} // namespace crass
