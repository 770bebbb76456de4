#pragma once

#include <crass/core/point_grid.h>

#include <pcl/search/kdtree.h>
#include <pcl/search/search.h>

#include <atomic>
#include <memory>
#include <mutex>

#include <string>
#include <vector>

namespace crass {

/// A `pcl::search::Search` over a uniform grid of cells (`crass::PointGrid`): exact
/// k-nearest and radius searches, faster than a k-d tree on the evenly sampled
/// surfaces of body scans, with neighbours ordered by (distance, index) so that equal
/// distances never depend on the build. A k-nearest query whose neighbours lie more
/// beyond the cells next to its own (from the middle of a hole) is handed to a k-d tree over the
/// same points, built on the first such query; its ties at the k-th distance are FLANN's.
/// `makeSearch` picks this search when the cloud suits a grid and PCL's k-d tree
/// otherwise.
///
/// \code
/// auto search = std::make_shared<crass::GridSearch<pcl::PointNormal>>();
/// search->setInputCloud(cloud);            // optionally with indices
/// pcl::Indices nn; std::vector<float> d2;
/// search->nearestKSearch((*cloud)[0], 25, nn, d2);
/// \endcode
template <typename PointT>
class GridSearch : public pcl::search::Search<PointT> {
public:
  using Ptr = std::shared_ptr<GridSearch<PointT>>;
  using PointCloud = typename pcl::search::Search<PointT>::PointCloud;
  using PointCloudConstPtr = typename pcl::search::Search<PointT>::PointCloudConstPtr;

  /// `cell_size` > 0 fixes the grid's cell edge (cloud units); 0 chooses it.
  explicit GridSearch(float cell_size = 0.0f) : pcl::search::Search<PointT>("GridSearch", true), cell_size_(cell_size)
  {}

  /// Builds the grid over the finite points of `cloud` (of `indices` when given).
  void
  setInputCloud(const PointCloudConstPtr& cloud, const pcl::IndicesConstPtr& indices = pcl::IndicesConstPtr()) override;

  int
  nearestKSearch(const PointT& point,
                 int k,
                 pcl::Indices& k_indices,
                 std::vector<float>& k_sqr_distances) const override;

  /// As nearestKSearch, for a caller that knows no point lies closer to `point` than
  /// `at_least` (a sample in the middle of a hole, from its neighbour's distance): when
  /// that rules out the cells next to the query's, it goes to the k-d tree at once, as
  /// nearestKSearch would after finding them empty. Same results as nearestKSearch.
  int
  nearestKSearchBeyond(
      const PointT& point, int k, double at_least, pcl::Indices& k_indices, std::vector<float>& k_sqr_distances) const;

  int
  radiusSearch(const PointT& point,
               double radius,
               pcl::Indices& k_indices,
               std::vector<float>& k_sqr_distances,
               unsigned int max_nn = 0) const override;

  /// Results are always sorted (by distance, then index); the flag is kept for PCL.
  void
  setSortedResults(bool sorted) override
  {
    this->sorted_results_ = sorted;
  }

  /// The grid (cell size, occupancy, whether it suits the cloud).
  const PointGrid&
  grid() const
  {
    return grid_;
  }

private:
  /// The k nearest from the k-d tree, ordered as the grid orders them.
  int
  treeSearch(const PointT& point, int k, pcl::Indices& k_indices, std::vector<float>& k_sqr_distances) const;

  int
  copyOut(const std::vector<GridNeighbour>& found, pcl::Indices& k_indices, std::vector<float>& k_sqr_distances) const;

  /// The k-d tree for far queries, built once, on first use, by whichever thread
  /// needs it first.
  const pcl::search::KdTree<PointT>&
  tree() const;

  float cell_size_;
  PointGrid grid_;
  mutable std::mutex tree_mutex_;
  mutable std::unique_ptr<pcl::search::KdTree<PointT>> tree_;
  mutable std::atomic<const pcl::search::KdTree<PointT>*> tree_ready_{nullptr};
};

} // namespace crass
