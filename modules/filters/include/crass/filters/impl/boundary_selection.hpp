#pragma once

#include <crass/core/plane_fit.h>
#include <crass/core/wedge_angle.h>
#include <crass/filters/boundary_selection.h>
#include <crass/filters/impl/amd_estimation.hpp>
#include <crass/filters/input_checks.h>
#include <crass/filters/local_plane.h>
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>
#include <crass/filters/threads.h>

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>

#include <cmath>
#include <limits>

namespace crass {

namespace detail {

/// alpha_max of `centre` from its neighbours (indices into `cloud`, `self` excluded):
/// best-fit plane of neighbours and centre, projection, largest angular gap.
template <typename PointT>
double
wedgeAngleOf(const pcl::PointCloud<PointT>& cloud,
             pcl::index_t self,
             const pcl::Indices& neighbours,
             std::size_t count,
             std::vector<double>& angles)
{
  const Eigen::Vector3d p = positionOf(cloud[ix(self)]);
  const LocalMoments moments = localMoments(cloud, self, neighbours.data(), count);
  if (moments.used < 4) // fewer than three neighbours: nothing to close the fan
    return 2.0 * EIGEN_PI;
  const Plane plane = moments.plane();
  const Eigen::Vector3d ex = plane.axes.col(0);
  const Eigen::Vector3d ey = plane.axes.col(1);
  angles.clear();
  for (std::size_t k = 0; k < count; ++k) {
    if (neighbours[k] == self)
      continue;
    const Eigen::Vector3d d = positionOf(cloud[ix(neighbours[k])]) - p;
    const double x = d.dot(ex);
    const double y = d.dot(ey);
    if (x != 0.0 || y != 0.0)
      angles.push_back(std::atan2(y, x));
  }
  return maxAngularGap(angles);
}

} // namespace detail

template <typename PointT>
void
BoundarySelection<PointT>::applyFilter(pcl::Indices& indices)
{
  indices.clear();
  this->removed_indices_->clear();
  this->resolved_amd_ = 0.0;
  const auto& cloud = *this->input_;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  wedge_angles_.assign(cloud.size(), nan);
  centroid_offsets_.assign(cloud.size(), nan);
  if (!acceptCloud(cloud, *this->indices_, this->getClassName()))
    return;

  // The finite points are only needed to build a search or estimate the AMD; a caller
  // that hands in both (CavityFilling, the pipeline) skips that pass over the cloud.
  const SearchPtr search = this->resolveSearchAndAmd(this->input_);
  if (!this->acceptAmd(this->getClassName())) {
    this->removed_indices_->assign(this->indices_->begin(), this->indices_->end());
    if (this->negative_)
      indices = *this->indices_;
    return;
  }

  const double r_dist = this->parameters_.distance_radius.resolve(this->resolved_amd_);
  const double eps_dist = this->parameters_.distance_threshold.resolve(this->resolved_amd_);
  const double r_ang = this->parameters_.angle_radius.resolve(this->resolved_amd_);
  const double eps_angle = this->parameters_.wedge_angle_threshold;
  const bool all_angles = this->parameters_.compute_all_wedge_angles;
  const double r_big = std::max(r_dist, r_ang);
  const float r_dist2 = static_cast<float>(r_dist * r_dist);
  const float r_ang2 = static_cast<float>(r_ang * r_ang);

  const pcl::Indices& query = *this->indices_;
  std::vector<unsigned char> boundary(query.size(), 0);
  const int n = static_cast<int>(query.size());

  ParallelErrors errors;
#pragma omp parallel num_threads(resolveThreads(this->threads_))
  {
    pcl::Indices nn, nn_angle;
    std::vector<float> d2, d2_angle;
    std::vector<double> angles;
#pragma omp for schedule(dynamic, 512)
    for (int q = 0; q < n; ++q) {
      errors.run([&] {
        const pcl::index_t idx = query[ix(q)];
        const PointT& pt = cloud[ix(idx)];
        if (!pcl::isXYZFinite(pt))
          return;
        // One search at the larger radius serves both tests: results are sorted, so
        // each radius is a prefix of the list.
        search->radiusSearch(pt, r_big, nn, d2);
        const Eigen::Vector3d p = positionOf(pt);
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        std::size_t count = 0, in_angle = 0;
        for (std::size_t k = 0; k < nn.size(); ++k) {
          if (d2[k] <= r_dist2 && nn[k] != idx) {
            sum += positionOf(cloud[ix(nn[k])]);
            ++count;
          }
          if (d2[k] <= r_ang2)
            in_angle = k + 1;
        }
        const double offset = count == 0 ? std::numeric_limits<double>::infinity() : (p - sum / double(count)).norm();
        centroid_offsets_[ix(idx)] = static_cast<float>(offset);
        const bool passes_distance = offset >= eps_dist;
        if (!passes_distance && !all_angles)
          return;
        const double alpha = detail::wedgeAngleOf(cloud, idx, nn, in_angle, angles);
        wedge_angles_[ix(idx)] = static_cast<float>(alpha);
        if (passes_distance && alpha >= eps_angle)
          boundary[ix(q)] = 1;
      });
    }
  }
  errors.rethrow();

  // Serial compaction keeps the order of *indices_ whatever the thread count.
  indices.reserve(query.size());
  for (std::size_t q = 0; q < query.size(); ++q) {
    const bool keep = (boundary[q] != 0) != this->negative_;
    if (keep)
      indices.push_back(query[q]);
    else if (this->extract_removed_indices_)
      this->removed_indices_->push_back(query[q]);
  }
}

} // namespace crass
