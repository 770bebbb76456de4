#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h> // pcl::traits::has_normal_v
#include <pcl/types.h>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <type_traits>

namespace crass {

/// A point index (`pcl::index_t`, an OpenMP loop counter, an `Eigen::Index`) as the
/// `std::size_t` that subscripts a cloud or a vector: `cloud[ix(i)]`. The caller has
/// checked that it is not negative.
template <typename IndexT>
constexpr std::size_t
ix(IndexT i) noexcept
{
  static_assert(std::is_integral_v<IndexT>, "ix converts an integer index");
  return static_cast<std::size_t>(i);
}

/// A point's position in double precision.
template <typename PointT>
inline Eigen::Vector3d
positionOf(const PointT& p)
{
  return p.getVector3fMap().template cast<double>();
}

/// A point's normal in double precision (zero for types without normals).
template <typename PointT>
inline Eigen::Vector3d
normalOf(const PointT& p)
{
  if constexpr (pcl::traits::has_normal_v<PointT>)
    return Eigen::Vector3d(p.normal_x, p.normal_y, p.normal_z);
  else
    return Eigen::Vector3d::Zero();
}

/// True when the point has a finite, non-zero normal.
template <typename PointT>
inline bool
hasUsableNormal(const PointT& p)
{
  if constexpr (pcl::traits::has_normal_v<PointT>) {
    const Eigen::Vector3d n = normalOf(p);
    return n.allFinite() && n.squaredNorm() > 1e-12;
  }
  else {
    (void)p;
    return false;
  }
}

/// Indices of the points with finite x, y and z: of `indices` when given, else of the
/// whole cloud. NaN and Inf points are never handed to a search structure.
template <typename PointT>
pcl::Indices
finiteIndices(const pcl::PointCloud<PointT>& cloud, const pcl::Indices* indices = nullptr)
{
  pcl::Indices out;
  const auto keep = [&](pcl::index_t i) {
    const PointT& p = cloud[ix(i)];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
      out.push_back(i);
  };
  if (indices) {
    out.reserve(indices->size());
    for (pcl::index_t i : *indices)
      keep(i);
  }
  else {
    out.reserve(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i)
      keep(static_cast<pcl::index_t>(i));
  }
  return out;
}

} // namespace crass
