#pragma once

// The one copy between crass's point types (pcl::PointXYZ, pcl::PointNormal,
// pcl::PointXYZRGBNormal = PipelinePoint): what loading, the tools, the viewer and the
// assessment use to move a cloud from one to another.

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <limits>

namespace crass {

/// `p` as an `Out` point: its position; its normal and curvature where both types have
/// them (NaN normals where only `Out` has normals, as for a file without normals); its
/// colour where both have colour, white where only `Out` has colour.
template <typename Out, typename In>
Out
convertPoint(const In& p)
{
  Out q;
  q.x = p.x;
  q.y = p.y;
  q.z = p.z;
  if constexpr (pcl::traits::has_normal_v<Out>) {
    if constexpr (pcl::traits::has_normal_v<In>) {
      q.normal_x = p.normal_x;
      q.normal_y = p.normal_y;
      q.normal_z = p.normal_z;
    }
    else
      q.normal_x = q.normal_y = q.normal_z = std::numeric_limits<float>::quiet_NaN();
  }
  if constexpr (pcl::traits::has_curvature_v<Out> && pcl::traits::has_curvature_v<In>)
    q.curvature = p.curvature;
  if constexpr (pcl::traits::has_color_v<Out>) {
    if constexpr (pcl::traits::has_color_v<In>)
      q.rgba = p.rgba;
    else
      q.r = q.g = q.b = q.a = 255;
  }
  return q;
}

/// Every point of `cloud` as an `Out` point (convertPoint), unorganised, with the
/// input's is_dense.
template <typename Out, typename In>
pcl::PointCloud<Out>
convertCloud(const pcl::PointCloud<In>& cloud)
{
  pcl::PointCloud<Out> out;
  out.resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    out[i] = convertPoint<Out>(cloud[i]);
  out.is_dense = cloud.is_dense;
  return out;
}

} // namespace crass
