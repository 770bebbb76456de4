#pragma once

// crass-quality: a hash of accepted points that keeps new ones a spacing apart (the
// Poisson baseline's samples of its mesh, the oracle's fresh samples).

#include <Eigen/Core>

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace crass::quality {

/// Points accepted so far, hashed in cubes of the spacing, to keep new ones apart.
class Spacer {
public:
  explicit Spacer(double spacing) : spacing_(spacing) {}

  /// True when no remembered point lies within the spacing of `p`.
  bool
  clear(const Eigen::Vector3d& p) const
  {
    const Eigen::Vector3i c = cellOf(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == cells_.end())
            continue;
          for (const Eigen::Vector3d& q : it->second)
            if ((q - p).squaredNorm() < spacing_ * spacing_)
              return false;
        }
    return true;
  }

  void
  insert(const Eigen::Vector3d& p)
  {
    cells_[key(cellOf(p))].push_back(p);
  }

private:
  Eigen::Vector3i
  cellOf(const Eigen::Vector3d& p) const
  {
    return (p / spacing_).array().floor().cast<int>();
  }

  static std::uint64_t
  key(const Eigen::Vector3i& c)
  {
    const auto part = [](int v) { return std::uint64_t(std::uint32_t(v + (1 << 20)) & 0x1fffffu); };
    return (part(c.x()) << 42) | (part(c.y()) << 21) | part(c.z());
  }

  double spacing_;
  std::unordered_map<std::uint64_t, std::vector<Eigen::Vector3d>> cells_;
};

} // namespace crass::quality
