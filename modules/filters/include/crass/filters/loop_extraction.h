#pragma once

#include <crass/filters/cavity.h>
#include <crass/filters/filter_settings.h>
#include <crass/filters/rim_maps.h>

#include <pcl/PointIndices.h>
#include <pcl/pcl_base.h>

#include <memory>
#include <vector>

namespace crass {

/// Parameters of `LoopExtraction`. Lengths are in units of the local spacing h of
/// the boundary points (`RimMaps::local_spacing`).
struct LoopExtractionParameters {
  /// Two boundary points closer than this many h (the larger of their two spacings)
  /// belong to one loop when their void directions agree. Default 4 (scan lines 2.5
  /// spacings apart leave rim points up to about 4 h apart), reference 3-5.
  double link_radius = 4.0;
  /// ... agree: they differ by less than this angle, so the two sides of a thin
  /// strip between two holes (void directions opposite) stay apart. Radians;
  /// default 0.6 pi.
  double max_void_turn = 0.6 * EIGEN_PI;
  /// Loops with fewer points are dropped as noise. Default 6.
  std::size_t min_loop_points = 6;
  /// A loop whose rim walk did not return to its start is still closed when, seen
  /// from its centroid in its plane, its points leave no angular gap wider than this
  /// and its void directions none wider than `max_void_gap`. Default 0.35 pi.
  double max_centroid_gap = 0.35 * EIGEN_PI;
  /// See `max_centroid_gap`. Default 0.5 pi.
  double max_void_gap = 0.5 * EIGEN_PI;
  /// A closed loop is an opening (the surface curls inward, e.g. a mouth) when fewer
  /// than 90 % of its surface normals lie within this angle of its plane's normal,
  /// unless they face away from the rim's centre (see `min_facing_away`). Radians;
  /// default 80 degrees.
  double max_normal_angle = 80.0 / 180.0 * EIGEN_PI;
  /// Such spread rim normals face away from the rim's centre (the surface goes on round
  /// a convex part, a limb or the top of a head) when the mean cosine of each normal to
  /// the direction from its point to the rim's centroid is at most minus this, and 90 %
  /// of the rim points have normals of their own (tangent planes have no side). The
  /// loop is then no opening: see `max_wrap_gap`. Default 0.2.
  double min_facing_away = 0.2;
  /// Rim normals that face away from the rim's centre and, seen along their axis (the
  /// direction they are most nearly normal to: least eigenvalue of sum n n^T), turn
  /// all round it leaving no angular gap wider than this, mark the open end of a limb
  /// or a tube, tapered or not (an outer rim); with a wider gap the loop is a hole
  /// wrapped round a convex part, which the cavity filling's charts may fill. Radians;
  /// default 0.5 pi.
  double max_wrap_gap = 0.5 * EIGEN_PI;
  /// A hole at most this many h across (its rim's median spacing) is a sampling gap.
  /// Default 4.
  double sampling_gap_diameter = 4.0;
};

/// Groups boundary points into loops: connected components of a graph that links
/// close boundary points whose void directions agree, each ordered by a walk along
/// the rim (step along the rim tangent, normal x void direction, to the farthest
/// forward point), then classified (`CavityKind`): hole, sampling gap, outer rim of a
/// partial scan (the void faces away from the loop's centre), opening (the surface
/// curls inward), open fragment (the rim does not close).
///
/// The boundary points are `*indices_` (the output of `RobustBoundarySelection`);
/// its maps must be set with `setRimMaps`. Components are found in index order and
/// the ids are sequential, so the result does not depend on the thread count.
///
/// \code
/// crass::RobustBoundarySelection<pcl::PointNormal> select;
/// select.setInputCloud(cloud);
/// pcl::Indices boundary;
/// select.filter(boundary);
/// crass::LoopExtraction<pcl::PointNormal> loops;
/// loops.setInputCloud(cloud);
/// loops.setIndices(std::make_shared<const pcl::Indices>(boundary));
/// loops.setRimMaps(select.getMaps());
/// std::vector<crass::Cavity> cavities;
/// loops.extract(cavities);
/// \endcode
template <typename PointT>
class LoopExtraction : public pcl::PCLBase<PointT>, public FilterSettings<PointT, LoopExtractionParameters> {
public:
  using Ptr = std::shared_ptr<LoopExtraction<PointT>>;
  using ConstPtr = std::shared_ptr<const LoopExtraction<PointT>>;
  using Parameters = LoopExtractionParameters;

  LoopExtraction() = default;

  /// The maps of the robust boundary test over the same cloud (required).
  void
  setRimMaps(std::shared_ptr<const RimMaps> maps)
  {
    maps_ = std::move(maps);
  }

  /// Extracts and classifies the loops; an empty list (and a PCL_ERROR) on invalid
  /// input.
  void
  extract(std::vector<Cavity>& cavities);

  /// Same, each loop's points as `pcl::PointIndices`.
  void
  extract(std::vector<pcl::PointIndices>& cavities);

private:
  std::shared_ptr<const RimMaps> maps_;
};

} // namespace crass

#ifdef CRASS_NO_PRECOMPILE
#include <crass/filters/impl/loop_extraction.hpp>
#endif
