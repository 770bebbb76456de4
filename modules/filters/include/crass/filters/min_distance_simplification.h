#pragma once

#include <crass/core/length.h>
#include <crass/filters/amd_estimation.h>
#include <crass/filters/filter_settings.h>

#include <pcl/filters/filter_indices.h>
#include <pcl/search/search.h>

namespace crass {

/// Parameters of the minimum-distance simplification (paper Sec. 3.4 and 3.8).
struct MinDistanceSimplificationParameters {
  /// d_preSimpl / d_postSimpl: a point closer than this to an earlier kept point is
  /// removed. Cloud units or AMD; default 0.5 AMD (the paper keeps d_postSimpl below
  /// 1 AMD so that no measured point is lost).
  Length min_distance = Length::amd(0.5);
};

/// Greedy, deterministic simplification: the queried points are visited in the order
/// of `*indices_`; a point is kept unless a point kept before it lies closer than
/// `min_distance`. Put the points to protect first (e.g. the measured points before
/// the patch points) and they win every conflict. The neighbour searches run in
/// parallel; the greedy pass is sequential.
///
/// \code
/// crass::MinDistanceSimplification<pcl::PointNormal> simplify;
/// simplify.setInputCloud(filled);
/// pcl::Indices kept;
/// simplify.filter(kept);
/// \endcode
template <typename PointT>
class MinDistanceSimplification : public pcl::FilterIndices<PointT>,
                                  public FilterSettings<PointT, MinDistanceSimplificationParameters> {
public:
  using Ptr = std::shared_ptr<MinDistanceSimplification<PointT>>;
  using ConstPtr = std::shared_ptr<const MinDistanceSimplification<PointT>>;
  using Parameters = MinDistanceSimplificationParameters;
  using SearchPtr = typename pcl::search::Search<PointT>::Ptr;

  explicit MinDistanceSimplification(bool extract_removed_indices = false)
  : pcl::FilterIndices<PointT>(extract_removed_indices)
  {
    this->filter_name_ = "MinDistanceSimplification";
  }

protected:
  using pcl::FilterIndices<PointT>::applyFilter;
  void
  applyFilter(pcl::Indices& indices) override;

private:
};

} // namespace crass

#ifdef CRASS_NO_PRECOMPILE
#include <crass/filters/impl/min_distance_simplification.hpp>
#endif
