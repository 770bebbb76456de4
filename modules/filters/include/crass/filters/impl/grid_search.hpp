#pragma once

#include <crass/filters/grid_search.h>
#include <crass/filters/point_access.h>

#include <algorithm>
#include <cmath>

namespace crass {

namespace detail {

/// Scratch for one thread's searches: a search is const and shared between threads.
inline std::vector<GridNeighbour>&
gridScratch()
{
  thread_local std::vector<GridNeighbour> found;
  return found;
}

} // namespace detail

template <typename PointT>
void
GridSearch<PointT>::setInputCloud(const PointCloudConstPtr& cloud, const pcl::IndicesConstPtr& indices)
{
  this->input_ = cloud;
  this->indices_ = indices;
  std::vector<Eigen::Vector3f> positions;
  std::vector<std::int32_t> ids;
  const auto add = [&](pcl::index_t i) {
    const PointT& p = (*cloud)[ix(i)];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
      positions.emplace_back(p.x, p.y, p.z);
      ids.push_back(static_cast<std::int32_t>(i));
    }
  };
  if (cloud && indices) {
    positions.reserve(indices->size());
    ids.reserve(indices->size());
    for (pcl::index_t i : *indices)
      add(i);
  }
  else if (cloud) {
    positions.reserve(cloud->size());
    ids.reserve(cloud->size());
    for (std::size_t i = 0; i < cloud->size(); ++i)
      add(static_cast<pcl::index_t>(i));
  }
  grid_.build(positions, ids, cell_size_);
  // A new cloud: the next far query builds a new tree.
  tree_ready_.store(nullptr, std::memory_order_release);
  tree_.reset();
}

template <typename PointT>
const pcl::search::KdTree<PointT>&
GridSearch<PointT>::tree() const
{
  if (const auto* ready = tree_ready_.load(std::memory_order_acquire))
    return *ready;
  const std::lock_guard<std::mutex> lock(tree_mutex_);
  if (!tree_) {
    tree_ = std::make_unique<pcl::search::KdTree<PointT>>(true);
    tree_->setInputCloud(this->input_, this->indices_);
    tree_ready_.store(tree_.get(), std::memory_order_release);
  }
  return *tree_;
}

template <typename PointT>
int
GridSearch<PointT>::copyOut(const std::vector<GridNeighbour>& found,
                            pcl::Indices& k_indices,
                            std::vector<float>& k_sqr_distances) const
{
  k_indices.resize(found.size());
  k_sqr_distances.resize(found.size());
  for (std::size_t j = 0; j < found.size(); ++j) {
    k_indices[j] = static_cast<pcl::index_t>(found[j].id);
    k_sqr_distances[j] = found[j].squared_distance;
  }
  return static_cast<int>(found.size());
}

template <typename PointT>
int
GridSearch<PointT>::nearestKSearch(const PointT& point,
                                   int k,
                                   pcl::Indices& k_indices,
                                   std::vector<float>& k_sqr_distances) const
{
  std::vector<GridNeighbour>& found = detail::gridScratch();
  const Eigen::Vector3f query(point.x, point.y, point.z);
  const std::size_t wanted = k > 0 ? static_cast<std::size_t>(k) : 0;
  if (grid_.nearestNear(query, wanted, found, 1))
    return copyOut(found, k_indices, k_sqr_distances);
  return treeSearch(point, k, k_indices, k_sqr_distances);
}

template <typename PointT>
int
GridSearch<PointT>::nearestKSearchBeyond(
    const PointT& point, int k, double at_least, pcl::Indices& k_indices, std::vector<float>& k_sqr_distances) const
{
  // nearestKSearch asks the cells round the query first: when they cannot hold the
  // answer, straight to the tree.
  if (k > 0 && grid_.ringSearchFails(Eigen::Vector3f(point.x, point.y, point.z), 1, at_least))
    return treeSearch(point, k, k_indices, k_sqr_distances);
  return nearestKSearch(point, k, k_indices, k_sqr_distances);
}

template <typename PointT>
int
GridSearch<PointT>::treeSearch(const PointT& point,
                               int k,
                               pcl::Indices& k_indices,
                               std::vector<float>& k_sqr_distances) const
{
  // Far from every point: the tree, its answer ordered like the grid's.
  std::vector<GridNeighbour>& found = detail::gridScratch();
  tree().nearestKSearch(point, k, k_indices, k_sqr_distances);
  found.resize(k_indices.size());
  for (std::size_t j = 0; j < found.size(); ++j)
    found[j] = {k_sqr_distances[j], static_cast<std::int32_t>(k_indices[j])};
  std::sort(found.begin(), found.end(), [](const GridNeighbour& a, const GridNeighbour& b) {
    return a.squared_distance < b.squared_distance || (a.squared_distance == b.squared_distance && a.id < b.id);
  });
  return copyOut(found, k_indices, k_sqr_distances);
}

template <typename PointT>
int
GridSearch<PointT>::radiusSearch(const PointT& point,
                                 double radius,
                                 pcl::Indices& k_indices,
                                 std::vector<float>& k_sqr_distances,
                                 unsigned int max_nn) const
{
  std::vector<GridNeighbour>& found = detail::gridScratch();
  grid_.within(Eigen::Vector3f(point.x, point.y, point.z), radius, found, max_nn);
  return copyOut(found, k_indices, k_sqr_distances);
}

} // namespace crass
