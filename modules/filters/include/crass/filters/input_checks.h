#pragma once

#include <crass/filters/point_access.h>

#include <pcl/console/print.h>
#include <pcl/point_cloud.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace crass {

/// The largest coordinate magnitude the filters accept, in cloud units. Two points
/// this far out have squared distances up to 12e36, still a float (FLT_MAX is 3.4e38);
/// past it the squared distances of the k-d tree overflow to infinity and FLANN
/// aborts the process on an assertion. Scans in metres, millimetres or micrometres are
/// far below it.
constexpr double kMaxCoordinate = 1e18;

/// Why `cloud` cannot go to a filter, or "" when it can: an index of `indices` (the
/// points queried) outside the cloud, or a finite coordinate of any point beyond
/// kMaxCoordinate (every point may be searched, so all are checked).
template <typename PointT>
std::string
inputProblem(const pcl::PointCloud<PointT>& cloud, const pcl::Indices& indices)
{
  char text[160];
  for (std::size_t k = 0; k < indices.size(); ++k)
    if (indices[k] < 0 || ix(indices[k]) >= cloud.size()) {
      std::snprintf(text, sizeof text, "index %lld (entry %zu of the indices) is outside the %zu-point cloud",
                    static_cast<long long>(indices[k]), k, cloud.size());
      return text;
    }
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const PointT& p = cloud[i];
    for (const float v : {p.x, p.y, p.z})
      if (std::isfinite(v) && std::abs(double(v)) > kMaxCoordinate) {
        std::snprintf(text, sizeof text,
                      "point %zu has the coordinate %g; coordinates beyond +-%g are refused "
                      "(their squared distances overflow float)",
                      i, double(v), kMaxCoordinate);
        return text;
      }
  }
  return {};
}

/// Why the point indices `ids` (a cavity's boundary, say) cannot be used with `cloud`,
/// or "": one is negative or past the end. `what` names the list in the message.
template <typename PointT>
std::string
indicesProblem(const pcl::PointCloud<PointT>& cloud, const pcl::Indices& ids, const std::string& what)
{
  for (const pcl::index_t i : ids)
    if (i < 0 || ix(i) >= cloud.size())
      return what + " holds the index " + std::to_string(i) + ", outside the " + std::to_string(cloud.size()) +
             "-point cloud";
  return {};
}

/// Why the normals of `cloud` cannot be used, or "": more than a tenth of the finite
/// points have a NaN, infinite or zero normal (a cloud whose normals were never
/// computed). A few such points are fine: the tests fall back to a local plane there.
template <typename PointT>
std::string
normalsProblem(const pcl::PointCloud<PointT>& cloud, const pcl::Indices& finite)
{
  if constexpr (pcl::traits::has_normal_v<PointT>) {
    std::size_t unusable = 0;
    for (const pcl::index_t i : finite)
      unusable += !hasUsableNormal(cloud[ix(i)]);
    if (10 * unusable > finite.size())
      return std::to_string(unusable) + " of " + std::to_string(finite.size()) +
             " points have a NaN or zero normal; estimate the normals first (crass::NormalEstimation) "
             "or pass a pcl::PointXYZ cloud";
  }
  (void)cloud;
  (void)finite;
  return {};
}

/// Logs `problem` as the filter's PCL_ERROR and returns false when it is not empty.
inline bool
acceptInput(const std::string& problem, const std::string& filter)
{
  if (problem.empty())
    return true;
  PCL_ERROR("[crass::%s::applyFilter] %s; output left unchanged.\n", filter.c_str(), problem.c_str());
  return false;
}

/// The checks every filter starts with (`filter` is its class name, for the
/// PCL_ERROR): false when `cloud` is empty or `inputProblem` refuses it with the
/// queried `indices`.
template <typename PointT>
bool
acceptCloud(const pcl::PointCloud<PointT>& cloud, const pcl::Indices& indices, const std::string& filter)
{
  if (cloud.empty()) {
    PCL_ERROR("[crass::%s::applyFilter] The input cloud is empty.\n", filter.c_str());
    return false;
  }
  return acceptInput(inputProblem(cloud, indices), filter);
}

/// Logs the filter's PCL_ERROR and returns false when fewer than `needed` of the points
/// (`finite` of them) are finite.
inline bool
acceptFiniteCount(std::size_t finite, std::size_t needed, const std::string& filter)
{
  if (finite >= needed)
    return true;
  PCL_ERROR("[crass::%s::applyFilter] The input cloud has %zu finite points; at least %zu are needed. Output "
            "left unchanged.\n",
            filter.c_str(), finite, needed);
  return false;
}

} // namespace crass
