#pragma once

#include <crass/core/average_minimum_distance.h>
#include <crass/filters/amd_estimation.h>
#include <crass/filters/point_access.h>

#include <cmath>
#include <vector>

namespace crass {

template <typename PointT>
double
estimateAmd(const pcl::PointCloud<PointT>& cloud,
            const pcl::Indices& points,
            const pcl::search::Search<PointT>& search,
            const AmdParameters& parameters)
{
  if (points.size() < 2)
    return 0.0;
  const std::vector<std::size_t> sample = sampleIndices(points.size(), parameters.sample_size, parameters.seed);
  std::vector<double> nearest(sample.size(), 0.0);
  pcl::Indices nn;
  std::vector<float> d2;
  for (std::size_t s = 0; s < sample.size(); ++s) {
    const PointT& p = cloud[ix(points[sample[s]])];
    // A few neighbours, more only when the first ones all coincide with p.
    for (int k : {4, 32}) {
      if (search.nearestKSearch(p, k, nn, d2) <= 0)
        break;
      bool found = false;
      for (float d : d2)
        if (d > 0.0f) {
          nearest[s] = std::sqrt(double(d));
          found = true;
          break;
        }
      if (found || static_cast<int>(nn.size()) < k)
        break;
    }
  }
  return averageMinimumDistance(nearest);
}

} // namespace crass
