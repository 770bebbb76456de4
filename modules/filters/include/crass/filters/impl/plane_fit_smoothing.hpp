#pragma once

#include <crass/core/plane_fit.h>
#include <crass/filters/impl/amd_estimation.hpp>
#include <crass/filters/input_checks.h>
#include <crass/filters/plane_fit_smoothing.h>
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>
#include <crass/filters/threads.h>

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>

namespace crass {

template <typename PointT>
void
PlaneFitSmoothing<PointT>::applyFilter(PointCloud& output)
{
  const auto& cloud = *this->input_;
  output = cloud;
  this->resolved_amd_ = 0.0;
  if (!acceptCloud(cloud, *this->indices_, this->getClassName()))
    return;
  const pcl::Indices finite = finiteIndices(cloud);
  if (!acceptFiniteCount(finite.size(), 2, this->getClassName()))
    return;
  const SearchPtr search = this->resolveSearchAndAmd(this->input_, &finite);
  if (this->parameters_.radius.isAmd() && !this->acceptAmd(this->getClassName()))
    return;
  const double radius = this->parameters_.radius.resolve(this->resolved_amd_);
  const pcl::Indices& query = *this->indices_;
  const int n = static_cast<int>(query.size());

  ParallelErrors errors;
#pragma omp parallel num_threads(resolveThreads(this->threads_))
  {
    pcl::Indices nn;
    std::vector<float> d2;
#pragma omp for schedule(dynamic, 512)
    for (int q = 0; q < n; ++q) {
      errors.run([&] {
        const auto idx = ix(query[ix(q)]);
        const PointT& pt = cloud[idx];
        if (!pcl::isXYZFinite(pt) || search->radiusSearch(pt, radius, nn, d2) < 3)
          return;
        const Eigen::Vector3d p = positionOf(pt);
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
        for (pcl::index_t j : nn) {
          const Eigen::Vector3d d = positionOf(cloud[ix(j)]) - p;
          sum += d;
          outer += d * d.transpose();
        }
        const Eigen::Vector3d mean = sum / double(nn.size());
        const Plane plane = fitPlane(mean, outer / double(nn.size()) - mean * mean.transpose());
        const Eigen::Vector3d normal = plane.normal();
        const Eigen::Vector3d moved = p - normal * normal.dot(-mean); // (p - (p + mean)) . n
        output[idx].getVector3fMap() = moved.cast<float>();
        if constexpr (pcl::traits::has_normal_v<PointT>) {
          if (this->parameters_.update_normals) {
            const Eigen::Vector3d old = normalOf(pt);
            const Eigen::Vector3d oriented = old.dot(normal) < 0.0 ? Eigen::Vector3d(-normal) : normal;
            output[idx].normal_x = static_cast<float>(oriented.x());
            output[idx].normal_y = static_cast<float>(oriented.y());
            output[idx].normal_z = static_cast<float>(oriented.z());
          }
        }
      });
    }
  }
  errors.rethrow();
}

} // namespace crass
