#pragma once

#include <crass/filters/filter_settings.h>
#include <crass/filters/neighbour_table.h>
#include <crass/filters/rim_maps.h>

#include <pcl/filters/filter_indices.h>
#include <pcl/search/search.h>

#include <Eigen/Core>

#include <memory>

namespace crass {

/// Parameters of the robust boundary test. Lengths are in units of the local
/// spacing h (the mean nearest-neighbour distance around each point), so the test
/// adapts to dense and sparse areas of one scan; none depends on the global AMD.
struct RobustBoundaryParameters {
  /// k: nearest neighbours of the test, projected on the tangent plane. Default 24,
  /// reference 16-32 (fewer flag the interior of irregular samplings, more lose the
  /// rim of small holes).
  int neighbours = 24;
  /// Neighbours whose nearest-neighbour distances are averaged (with the point's own)
  /// into h. Default 6.
  int spacing_neighbours = 6;
  /// Strong boundary point: gap angle at least this (radians; default 0.5 pi,
  /// reference 0.45-0.6 pi) ...
  double strong_gap_angle = 0.5 * EIGEN_PI;
  /// ... and an empty circle of at least this radius, in h (default 1.25, reference
  /// 1.1-1.6; interior points of blue-noise samplings have 0.55-0.9, the exposed
  /// points of a rim 0.9-5).
  double strong_empty_circle = 1.25;
  /// Weak boundary point: gap angle at least this (default 0.4 pi) ...
  double weak_gap_angle = 0.4 * EIGEN_PI;
  /// ... and an empty circle of at least this radius, in h (default 0.9).
  double weak_empty_circle = 0.9;
  /// Hysteresis: a weak point is kept when a chain of weak points, each within this
  /// many h of the next, links it to a strong point. Default 2.0.
  double hysteresis_radius = 2.0;
};

/// Selects the boundary points of cavities on irregular, adaptive, anisotropic or
/// noisy samplings (the default boundary test of crass; the paper's test is
/// `BoundarySelection`).
///
/// For each queried point: its k nearest neighbours are projected on the tangent
/// plane (the point's normal, or the PCA plane of the neighbours for types without
/// normals); the largest angular gap between them and the bisector of that gap (the
/// direction into the void) are found; the largest empty circle through the point,
/// centred on the bisector, is measured in units of the local spacing h. Strong
/// points have a wide gap and a large empty circle; weak points a narrower gap and a
/// smaller circle, and are kept only when linked to a strong point through weak
/// points (hysteresis), which closes the breaks of ragged rims. A point with fewer
/// than three neighbours is strong.
///
/// Every queried index ends in exactly one of kept / removed (`setNegative` swaps
/// them); neighbours are searched in the whole input. The maps (`getMaps()`) hold
/// the gap angle, empty circle, local spacing, strength and the void and surface
/// directions for every queried point; `LoopExtraction` groups the selected points
/// into loops with them.
///
/// \code
/// crass::RobustBoundarySelection<pcl::PointNormal> select;
/// select.setInputCloud(cloud);
/// pcl::Indices boundary;
/// select.filter(boundary);
/// const crass::RimMaps& maps = *select.getMaps();
/// \endcode
template <typename PointT>
class RobustBoundarySelection : public pcl::FilterIndices<PointT>,
                                public FilterSettings<PointT, RobustBoundaryParameters> {
public:
  using Ptr = std::shared_ptr<RobustBoundarySelection<PointT>>;
  using ConstPtr = std::shared_ptr<const RobustBoundarySelection<PointT>>;
  using Parameters = RobustBoundaryParameters;
  using SearchPtr = typename pcl::search::Search<PointT>::Ptr;

  explicit RobustBoundarySelection(bool extract_removed_indices = false)
  : pcl::FilterIndices<PointT>(extract_removed_indices), maps_(std::make_shared<RimMaps>())
  {
    this->filter_name_ = "RobustBoundarySelection";
  }

  /// The per-point maps of the last run (indexed like the input cloud).
  std::shared_ptr<const RimMaps>
  getMaps() const
  {
    return maps_;
  }

  /// Neighbour lists an earlier pass found over the same positions
  /// (`NormalEstimation::getNeighbourTable`): taken instead of a search when its
  /// queries are exactly this filter's indices and its rows hold at least `neighbours`
  /// points, else ignored. The result is the same either way.
  void
  setNeighbourTable(std::shared_ptr<const NeighbourTable> table)
  {
    table_ = std::move(table);
  }

protected:
  using pcl::FilterIndices<PointT>::applyFilter;
  void
  applyFilter(pcl::Indices& indices) override;

private:
  std::shared_ptr<RimMaps> maps_;
  std::shared_ptr<const NeighbourTable> table_;
};

} // namespace crass

#ifdef CRASS_NO_PRECOMPILE
#include <crass/filters/impl/robust_boundary_selection.hpp>
#endif
