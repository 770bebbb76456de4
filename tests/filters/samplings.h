#pragma once

// Planar test clouds in the samplings real scanners produce, with holes of known
// rims: the robust boundary test must tell rim from interior on all of them.

#include "fixtures.h"

#include <crass/core/random.h>

#include <cmath>
#include <string>
#include <unordered_map>

namespace crass::test {

enum class Sampling { Lattice, Poisson, Random, ScanLines, Noisy };

inline const char*
toString(Sampling s)
{
  switch (s) {
  case Sampling::Lattice: return "lattice";
  case Sampling::Poisson: return "poisson";
  case Sampling::Random: return "random";
  case Sampling::ScanLines: return "scanlines";
  case Sampling::Noisy: return "noisy";
  }
  return "?";
}

/// Points of [0, width] x [0, height] at z = 0 (normals +z) at a mean spacing of
/// about 1, sampled as `sampling` says, without the points inside `holes`.
///  - Lattice: the hexagonal grid (nearest-neighbour distance exactly 1).
///  - Poisson: dart throwing with a minimum distance of 0.75 (blue noise).
///  - Random: independent uniform points (nearest distances down to ~0.05).
///  - ScanLines: lines 2.5 apart along y, points 0.4 apart along each line, jittered.
///  - Noisy: the lattice moved along z by a Gaussian of 0.25.
inline pcl::PointCloud<pcl::PointNormal>::Ptr
samplePlane(Sampling sampling, double width, double height, const std::vector<Hole>& holes, std::uint64_t seed = 7)
{
  SplitMix64 rng(seed);
  pcl::PointCloud<pcl::PointNormal> raw;
  const auto add = [&](double x, double y, double z) {
    pcl::PointNormal p;
    p.x = float(x);
    p.y = float(y);
    p.z = float(z);
    p.normal_x = p.normal_y = 0.0f;
    p.normal_z = 1.0f;
    p.curvature = 0.0f;
    raw.push_back(p);
  };
  const double area_per_point = std::sqrt(3.0) / 2.0; // as the unit hexagonal grid
  const auto count = static_cast<std::size_t>(width * height / area_per_point);
  switch (sampling) {
  case Sampling::Lattice:
  case Sampling::Noisy:
    for (const auto& p : makeHexPlane(width, height, 1.0)) {
      double z = 0.0;
      if (sampling == Sampling::Noisy) { // Box-Muller
        const double u1 = std::max(rng.uniform(), 1e-300), u2 = rng.uniform();
        z = 0.25 * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * EIGEN_PI * u2);
      }
      add(p.x, p.y, z);
    }
    break;
  case Sampling::Random:
    for (std::size_t k = 0; k < count; ++k)
      add(width * rng.uniform(), height * rng.uniform(), 0.0);
    break;
  case Sampling::Poisson: {
    const double r = 0.75;
    std::unordered_map<long long, std::vector<Eigen::Vector2d>> grid;
    const auto key = [](long long i, long long j) { return i * 1000003LL + j; };
    std::size_t misses = 0;
    while (raw.size() < count && misses < 200000) {
      const Eigen::Vector2d c(width * rng.uniform(), height * rng.uniform());
      const long long i = static_cast<long long>(c.x() / r), j = static_cast<long long>(c.y() / r);
      bool ok = true;
      for (long long di = -1; di <= 1 && ok; ++di)
        for (long long dj = -1; dj <= 1 && ok; ++dj)
          if (auto it = grid.find(key(i + di, j + dj)); it != grid.end())
            for (const auto& q : it->second)
              ok = ok && (q - c).norm() >= r;
      if (!ok) {
        ++misses;
        continue;
      }
      grid[key(i, j)].push_back(c);
      add(c.x(), c.y(), 0.0);
    }
    break;
  }
  case Sampling::ScanLines:
    for (double y = 0.0; y <= height; y += 2.5)
      for (double x = 0.0; x <= width; x += 0.4)
        add(x + 0.1 * (rng.uniform() - 0.5), y + 0.2 * (rng.uniform() - 0.5), 0.0);
    break;
  }
  return withoutHoles(raw, holes);
}

} // namespace crass::test
