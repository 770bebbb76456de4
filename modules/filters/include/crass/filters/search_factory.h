#pragma once

#include <crass/filters/impl/grid_search.hpp>

#include <pcl/point_cloud.h>
#include <pcl/search/kdtree.h>

namespace crass {

/// The search structure crass builds when a filter was given none, over `points` of
/// `cloud` (pass finite indices only): a `GridSearch` when the sampling suits a grid
/// (the even spacing of a scan; `PointGrid::efficient`), else PCL's k-d tree. Both are
/// exact and sort radius searches by distance, so every stage sees neighbours in the
/// same order; the grid also orders equal distances by index.
template <typename PointT>
typename pcl::search::Search<PointT>::Ptr
makeSearch(const typename pcl::PointCloud<PointT>::ConstPtr& cloud, const pcl::Indices& points)
{
  const auto shared = std::make_shared<const pcl::Indices>(points);
  auto grid = std::make_shared<GridSearch<PointT>>();
  grid->setInputCloud(cloud, shared);
  if (grid->grid().efficient())
    return grid;
  auto tree = std::make_shared<pcl::search::KdTree<PointT>>(true);
  tree->setInputCloud(cloud, shared);
  return tree;
}

} // namespace crass
