#pragma once

#include <crass/core/length.h>
#include <crass/filters/amd_estimation.h>
#include <crass/filters/cavity.h>
#include <crass/filters/filter_settings.h>

#include <pcl/PointIndices.h>
#include <pcl/pcl_base.h>

#include <vector>

namespace crass {

/// Parameters of the cavity extraction (paper Sec. 3.6, Table 6).
struct CavityExtractionParameters {
  /// d_maxExtnd: the largest step between consecutive polyline points, and the
  /// largest gap between the ends of a closed polyline. Cloud units or AMD; default
  /// 10 AMD, reference > 2.95 AMD.
  Length max_extension_distance = Length::amd(10.0);
  /// phi_forbidDir: a candidate extends a polyline end only when the angle at the end
  /// between the previous point and the candidate is larger than this (no sharp
  /// turn back). Radians; default 0.048 pi, reference 0-0.17 pi.
  double forbidden_direction_angle = 0.048 * EIGEN_PI;
  /// Free boundary points this close to a finished polyline join its cavity (the
  /// boundary is a strip a few points wide). Default 2 AMD.
  Length absorb_distance = Length::amd(2.0);
  /// Cavities with fewer boundary points (after absorption) are dropped as noise.
  std::size_t min_cavity_points = 10;
  /// A cavity whose polyline ends did not meet is still closed when its boundary
  /// band, seen from its centroid in its plane, leaves no angular gap wider than
  /// this (a rim that the growth left in pieces). Radians; default 0.25 pi. An open
  /// rim (the edge of a partial scan) leaves a gap of about pi or more.
  double max_closure_gap = 0.25 * EIGEN_PI;
};

/// Groups boundary points into cavities by the paper's polyline growth (Sec. 3.6).
///
/// The boundary points are `*indices_` (for example the output of
/// `BoundarySelection`). Seeds are taken in index order: a free point and its
/// nearest free boundary neighbour within d_maxExtnd start a polyline; each end then
/// grows by the nearest free boundary point within d_maxExtnd whose turn angle is
/// above phi_forbidDir, until neither end can grow or the ends meet (the other end
/// is nearer than any free candidate: the loop is closed). Free boundary points
/// within `absorb_distance` of the cavity join it, transitively (the strip), and a
/// band that surrounds its centroid counts as closed (`max_closure_gap`). The
/// neighbour searches run in parallel (`setNumberOfThreads`); the growth is
/// sequential, since each polyline depends on the points taken before it.
///
/// \code
/// crass::CavityExtraction<pcl::PointNormal> extraction;
/// extraction.setInputCloud(cloud);
/// extraction.setIndices(boundary);          // from BoundarySelection
/// extraction.setAmd(amd);
/// std::vector<crass::Cavity> cavities;
/// extraction.extract(cavities);
/// \endcode
template <typename PointT>
class CavityExtraction : public pcl::PCLBase<PointT>, public FilterSettings<PointT, CavityExtractionParameters> {
public:
  using Ptr = std::shared_ptr<CavityExtraction<PointT>>;
  using ConstPtr = std::shared_ptr<const CavityExtraction<PointT>>;
  using Parameters = CavityExtractionParameters;

  CavityExtraction() = default;

  /// Extracts the cavities; an empty list (and a PCL_ERROR) on invalid input.
  void
  extract(std::vector<Cavity>& cavities);

  /// Same, each cavity's boundary set as `pcl::PointIndices`.
  void
  extract(std::vector<pcl::PointIndices>& cavities);

private:
};

} // namespace crass

#ifdef CRASS_NO_PRECOMPILE
#include <crass/filters/impl/cavity_extraction.hpp>
#endif
