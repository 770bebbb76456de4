#include <crass/core/average_minimum_distance.h>
#include <crass/core/random.h>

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

std::vector<std::size_t>
sampleIndices(std::size_t population, std::size_t count, std::uint64_t seed)
{
  std::vector<std::size_t> all(population);
  std::iota(all.begin(), all.end(), std::size_t{0});
  if (count >= population)
    return all;
  // Partial Fisher-Yates: the first `count` slots end up a uniform sample.
  SplitMix64 random(seed);
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t pick = k + random.below(population - k);
    std::swap(all[k], all[pick]);
  }
  all.resize(count);
  std::sort(all.begin(), all.end());
  return all;
}

} // namespace crass
