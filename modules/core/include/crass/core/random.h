#pragma once

#include <cstddef>
#include <cstdint>

namespace crass {

/// SplitMix64: a tiny random generator whose output is fixed by its definition
/// (unlike the standard distributions, which differ between libraries), so a seed
/// gives the same numbers on every platform.
class SplitMix64 {
public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

  std::uint64_t
  next()
  {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }

  /// Uniform in [0, 1).
  double
  uniform()
  {
    return double(next() >> 11) * (1.0 / 9007199254740992.0);
  }

  /// Uniform in [0, n) for n > 0.
  std::size_t
  below(std::size_t n)
  {
    return static_cast<std::size_t>(next() % n);
  }

private:
  std::uint64_t state_;
};

} // namespace crass
