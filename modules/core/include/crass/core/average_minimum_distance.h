#pragma once

#include <cstdint>
#include <vector>

namespace crass {

/// Average minimum distance (AMD, paper Sec. 3.1) from the nearest-neighbour
/// distances of a sample of points. Zero distances (duplicated points) and non-finite
/// values are skipped, or duplicates would collapse the AMD. Returns 0 when no
/// usable distance is left.
double
averageMinimumDistance(const std::vector<double>& nearest_distances);

/// `count` distinct indices out of [0, population), chosen by a seeded generator
/// whose sequence is the same on every platform. All indices, in order, when
/// count >= population. The result is sorted.
std::vector<std::size_t>
sampleIndices(std::size_t population, std::size_t count, std::uint64_t seed);

} // namespace crass
