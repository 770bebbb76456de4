#pragma once

#include <crass/core/length.h>
#include <crass/filters/amd_estimation.h>
#include <crass/filters/filter_settings.h>

#include <pcl/filters/filter.h>
#include <pcl/search/search.h>

namespace crass {

/// Parameters of the plane-fit smoothing (paper Sec. 3.4 and 3.8).
struct PlaneFitSmoothingParameters {
  /// r_preSmooth / r_postSmooth: radius of the neighbourhood whose best-fit plane a
  /// point is projected onto. Cloud units or AMD; default 1.5 AMD.
  Length radius = Length::amd(1.5);
  /// Replace the normal of a moved point by its plane's normal (oriented like the old
  /// one). Only for point types with normals.
  bool update_normals = true;
};

/// Projects points onto the PCA plane of their spherical neighbourhood (the paper's
/// pre- and post-processing smoothing).
///
/// Unlike most PCL filters the output is the whole input cloud, in order: only the
/// queried points (`*indices_`, all by default) move; the others are copied
/// unchanged. This is what post-processing near the patches needs. Planes are fitted
/// to the input positions, so the result does not depend on the order or the thread
/// count. Points with fewer than three neighbours stay where they are.
///
/// \code
/// crass::PlaneFitSmoothing<pcl::PointNormal> smooth;
/// smooth.setInputCloud(cloud);
/// smooth.filter(smoothed);
/// \endcode
template <typename PointT>
class PlaneFitSmoothing : public pcl::Filter<PointT>, public FilterSettings<PointT, PlaneFitSmoothingParameters> {
public:
  using Ptr = std::shared_ptr<PlaneFitSmoothing<PointT>>;
  using ConstPtr = std::shared_ptr<const PlaneFitSmoothing<PointT>>;
  using Parameters = PlaneFitSmoothingParameters;
  using PointCloud = pcl::PointCloud<PointT>;
  using SearchPtr = typename pcl::search::Search<PointT>::Ptr;

  PlaneFitSmoothing() : pcl::Filter<PointT>(false) { this->filter_name_ = "PlaneFitSmoothing"; }

protected:
  using pcl::Filter<PointT>::applyFilter;
  void
  applyFilter(PointCloud& output) override;

private:
};

} // namespace crass

#ifdef CRASS_NO_PRECOMPILE
#include <crass/filters/impl/plane_fit_smoothing.hpp>
#endif
