#pragma once

#include <crass/filters/impl/amd_estimation.hpp>
#include <crass/filters/min_distance_simplification.h>
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>

namespace crass {

template <typename PointT>
void
MinDistanceSimplification<PointT>::applyFilter(pcl::Indices& indices)
{
  indices.clear();
  this->removed_indices_->clear();
  resolved_amd_ = 0.0;
  const auto& cloud = *this->input_;
  const pcl::Indices& query = *this->indices_;
  const pcl::Indices finite = finiteIndices(cloud);
  std::vector<unsigned char> kept(cloud.size(), 0);

  double distance = 0.0;
  if (finite.size() >= 2) {
    SearchPtr search = search_ ? search_ : makeSearch<PointT>(this->input_, finite);
    resolved_amd_ = amd_ > 0.0 ? amd_ : estimateAmd(cloud, finite, *search);
    distance = parameters_.min_distance.resolve(resolved_amd_);
    pcl::Indices nn;
    std::vector<float> d2;
    const float limit2 = static_cast<float>(distance * distance);
    for (pcl::index_t i : query) {
      const PointT& p = cloud[static_cast<std::size_t>(i)];
      if (!pcl::isXYZFinite(p))
        continue; // non-finite points are removed
      bool conflict = false;
      if (distance > 0.0) {
        search->radiusSearch(p, distance, nn, d2);
        for (std::size_t k = 0; k < nn.size() && !conflict; ++k)
          conflict = kept[static_cast<std::size_t>(nn[k])] != 0 && d2[k] < limit2;
      }
      if (!conflict)
        kept[static_cast<std::size_t>(i)] = 1;
    }
  }
  else {
    for (pcl::index_t i : query)
      if (pcl::isXYZFinite(cloud[static_cast<std::size_t>(i)]))
        kept[static_cast<std::size_t>(i)] = 1;
  }

  for (pcl::index_t i : query) {
    const bool keep = (kept[static_cast<std::size_t>(i)] != 0) != this->negative_;
    if (keep)
      indices.push_back(i);
    else if (this->extract_removed_indices_)
      this->removed_indices_->push_back(i);
  }
}

} // namespace crass
