#pragma once

#include <crass/filters/impl/amd_estimation.hpp>
#include <crass/filters/input_checks.h>
#include <crass/filters/min_distance_simplification.h>
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>
#include <crass/filters/threads.h>

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>

namespace crass {

template <typename PointT>
void
MinDistanceSimplification<PointT>::applyFilter(pcl::Indices& indices)
{
  indices.clear();
  this->removed_indices_->clear();
  this->resolved_amd_ = 0.0;
  const auto& cloud = *this->input_;
  if (!acceptCloud(cloud, *this->indices_, this->getClassName()))
    return;
  const pcl::Indices& query = *this->indices_;
  const pcl::Indices finite = finiteIndices(cloud);
  std::vector<unsigned char> kept(cloud.size(), 0);

  double distance = 0.0;
  if (finite.size() >= 2) {
    const SearchPtr search = this->resolveSearchAndAmd(this->input_, &finite);
    distance = this->parameters_.min_distance.resolve(this->resolved_amd_);
    const float limit2 = static_cast<float>(distance * distance);
    // Neighbour lists in parallel; the greedy pass that reads them is sequential.
    const int n = static_cast<int>(query.size());
    std::vector<pcl::Indices> near(query.size());
    if (distance > 0.0) {
      ParallelErrors errors;
#pragma omp parallel num_threads(resolveThreads(this->threads_))
      {
        std::vector<float> d2;
#pragma omp for schedule(dynamic, 1024)
        for (int q = 0; q < n; ++q) {
          errors.run([&] {
            const PointT& p = cloud[ix(query[ix(q)])];
            if (!pcl::isXYZFinite(p))
              return;
            pcl::Indices& list = near[ix(q)];
            search->radiusSearch(p, distance, list, d2);
            std::size_t keep = 0; // strictly closer than the limit only
            for (std::size_t k = 0; k < list.size(); ++k)
              if (d2[k] < limit2)
                list[keep++] = list[k];
            list.resize(keep);
          });
        }
      }
      errors.rethrow();
    }
    for (int q = 0; q < n; ++q) {
      const pcl::index_t i = query[ix(q)];
      if (!pcl::isXYZFinite(cloud[ix(i)]))
        continue; // non-finite points are removed
      bool conflict = false;
      for (pcl::index_t j : near[ix(q)])
        if (kept[ix(j)] != 0) {
          conflict = true;
          break;
        }
      if (!conflict)
        kept[ix(i)] = 1;
    }
  }
  else {
    for (pcl::index_t i : query)
      if (pcl::isXYZFinite(cloud[ix(i)]))
        kept[ix(i)] = 1;
  }

  for (pcl::index_t i : query) {
    const bool keep = (kept[ix(i)] != 0) != this->negative_;
    if (keep)
      indices.push_back(i);
    else if (this->extract_removed_indices_)
      this->removed_indices_->push_back(i);
  }
}

} // namespace crass
