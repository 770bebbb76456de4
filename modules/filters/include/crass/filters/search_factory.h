#pragma once

#include <pcl/point_cloud.h>
#include <pcl/search/kdtree.h>

namespace crass {

/// The search structure crass builds when a filter was given none: a k-d tree over
/// `points` of `cloud` (pass finite indices only). Results of radius searches are
/// sorted by distance, so every stage sees neighbours in the same order.
template <typename PointT>
typename pcl::search::Search<PointT>::Ptr
makeSearch(const typename pcl::PointCloud<PointT>::ConstPtr& cloud, const pcl::Indices& points)
{
  auto tree = std::make_shared<pcl::search::KdTree<PointT>>(true);
  tree->setInputCloud(cloud, std::make_shared<const pcl::Indices>(points));
  return tree;
}

} // namespace crass
