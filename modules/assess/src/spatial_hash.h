#pragma once

// A hashed uniform grid for fixed-radius neighbour queries over points that move
// between rebuilds (the body sampler's dart throwing and relaxation). Cells that
// collide in the hash only cost extra distance tests, never wrong answers.

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <vector>

namespace crass::detail {

class SpatialHash {
public:
  /// `cell` is the query radius the grid is built for; `capacity` sizes the table.
  SpatialHash(double cell, std::size_t capacity) : cell_(cell)
  {
    std::size_t buckets = 1024;
    while (buckets < 2 * capacity)
      buckets *= 2;
    mask_ = buckets - 1;
    head_.assign(buckets, -1);
  }

  void
  insert(int id, const Eigen::Vector3d& p)
  {
    if (static_cast<std::size_t>(id) >= next_.size())
      next_.resize(static_cast<std::size_t>(id) + 1, -1);
    const std::size_t b = bucket(cellOf(p));
    next_[static_cast<std::size_t>(id)] = head_[b];
    head_[b] = id;
  }

  /// Replaces the contents by `points` (ids = their indices), stored contiguously by
  /// bucket so that queries walk memory in order (much faster than insert() for many
  /// points).
  void
  build(const std::vector<Eigen::Vector3d>& points)
  {
    std::vector<std::size_t> of(points.size());
    start_.assign(head_.size() + 1, 0);
    for (std::size_t i = 0; i < points.size(); ++i) {
      of[i] = bucket(cellOf(points[i]));
      ++start_[of[i] + 1];
    }
    for (std::size_t b = 1; b < start_.size(); ++b)
      start_[b] += start_[b - 1];
    ids_.resize(points.size());
    stored_.resize(points.size());
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const std::size_t slot = fill[of[i]]++;
      ids_[slot] = static_cast<int>(i);
      stored_[slot] = points[i];
    }
  }

  /// After build(): calls `visit(id, position)` for every point in the 27 cells around
  /// `p`.
  template <typename Visit>
  void
  forNearBuilt(const Eigen::Vector3d& p, Visit&& visit) const
  {
    const Eigen::Vector3i c = cellOf(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const std::size_t b = bucket(c + Eigen::Vector3i(dx, dy, dz));
          for (std::size_t k = start_[b]; k < start_[b + 1]; ++k)
            visit(ids_[k], stored_[k]);
        }
  }

  /// Calls `visit(id)` for every point stored in the 27 cells around `p` (a superset
  /// of the points within `cell` of `p`); stops early when `visit` returns false.
  template <typename Visit>
  void
  forNear(const Eigen::Vector3d& p, Visit&& visit) const
  {
    const Eigen::Vector3i c = cellOf(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const std::size_t b = bucket(c + Eigen::Vector3i(dx, dy, dz));
          for (int id = head_[b]; id >= 0; id = next_[static_cast<std::size_t>(id)])
            if (!visit(id))
              return;
        }
  }

private:
  Eigen::Vector3i
  cellOf(const Eigen::Vector3d& p) const
  {
    return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / cell_)), static_cast<int>(std::floor(p.y() / cell_)),
                           static_cast<int>(std::floor(p.z() / cell_)));
  }

  std::size_t
  bucket(const Eigen::Vector3i& c) const
  {
    const std::uint64_t h = static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x())) * 73856093ULL ^
                            static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.y())) * 19349663ULL ^
                            static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.z())) * 83492791ULL;
    return static_cast<std::size_t>((h ^ (h >> 29)) & mask_);
  }

  double cell_;
  std::size_t mask_ = 0;
  std::vector<int> head_;
  std::vector<int> next_;
  std::vector<std::size_t> start_;
  std::vector<int> ids_;
  std::vector<Eigen::Vector3d> stored_;
};

} // namespace crass::detail
