#pragma once

#include <crass/core/length.h>
#include <crass/filters/amd_estimation.h>
#include <crass/filters/filter_settings.h>

#include <pcl/filters/filter_indices.h>
#include <pcl/search/search.h>

#include <Eigen/Core>

#include <vector>

namespace crass {

/// Parameters of the boundary-point selection (paper Sec. 3.5, Table 6).
struct BoundarySelectionParameters {
  /// r_dist: radius of the neighbourhood whose centroid is tested. Cloud units or AMD;
  /// default 1.5 AMD, reference range 1.25-1.75 AMD.
  Length distance_radius = Length::amd(1.5);
  /// eps_dist: a point passes the distance test when it lies at least this far from
  /// the centroid of its r_dist neighbours. Default 0.3 AMD (see docs/parameters.md),
  /// reference 0.2-0.6 AMD.
  Length distance_threshold = Length::amd(0.3);
  /// r_ang: radius of the neighbourhood of the wedge-angle test. Default 1.5 AMD,
  /// reference 1.25-1.75 AMD.
  Length angle_radius = Length::amd(1.5);
  /// eps_bangle: a point that passed the distance test is a boundary point when its
  /// largest wedge angle alpha_max is at least this. Radians; default 0.48 pi,
  /// reference 0.4-0.9 pi.
  double wedge_angle_threshold = 0.48 * EIGEN_PI;
  /// Compute alpha_max for every queried point, not only for those that passed the
  /// distance test (for the wedge-angle map of the viewer). Costs one plane fit per
  /// point; off by default.
  bool compute_all_wedge_angles = false;
};

/// Selects the boundary points of cavities with the paper's two tests (Sec. 3.5):
/// the distance |p - a| >= eps_dist from p to the centroid a of its neighbours within
/// r_dist, then, on the survivors, the wedge angle alpha_max >= eps_bangle, where
/// alpha_max is the largest angular gap (including the wrap-around gap) between the
/// neighbours within r_ang projected onto their best-fit plane (PCA of the neighbours
/// and p, not the normal). A point with fewer than three neighbours is a boundary
/// point; non-finite points never are.
///
/// The queried points are `*indices_`; neighbours are searched in the whole input.
/// Every queried index ends in exactly one of kept / removed (`setNegative` swaps
/// them). The per-point maps of alpha_max and of the centroid offset are kept for
/// the viewer (NaN where not computed).
///
/// \code
/// crass::BoundarySelection<pcl::PointNormal> select;
/// select.setInputCloud(cloud);
/// pcl::Indices boundary;
/// select.filter(boundary);             // lengths resolved against the cloud's AMD
/// const auto& alpha = select.getWedgeAngles();
/// \endcode
template <typename PointT>
class BoundarySelection : public pcl::FilterIndices<PointT>,
                          public FilterSettings<PointT, BoundarySelectionParameters> {
public:
  using Ptr = std::shared_ptr<BoundarySelection<PointT>>;
  using ConstPtr = std::shared_ptr<const BoundarySelection<PointT>>;
  using Parameters = BoundarySelectionParameters;
  using SearchPtr = typename pcl::search::Search<PointT>::Ptr;

  explicit BoundarySelection(bool extract_removed_indices = false) : pcl::FilterIndices<PointT>(extract_removed_indices)
  {
    this->filter_name_ = "BoundarySelection";
  }

  /// alpha_max per input point, radians (NaN where not computed).
  const std::vector<float>&
  getWedgeAngles() const
  {
    return wedge_angles_;
  }

  /// |p - a| per input point, cloud units (NaN where not computed).
  const std::vector<float>&
  getCentroidOffsets() const
  {
    return centroid_offsets_;
  }

protected:
  using pcl::FilterIndices<PointT>::applyFilter;
  void
  applyFilter(pcl::Indices& indices) override;

private:
  std::vector<float> wedge_angles_;
  std::vector<float> centroid_offsets_;
};

} // namespace crass

#ifdef CRASS_NO_PRECOMPILE
#include <crass/filters/impl/boundary_selection.hpp>
#endif
