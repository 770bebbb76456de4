#pragma once

#include <crass/core/length.h>
#include <crass/filters/amd_estimation.h>
#include <crass/filters/filter_settings.h>
#include <crass/filters/neighbour_table.h>

#include <pcl/filters/filter.h>
#include <pcl/search/search.h>
#include <pcl/type_traits.h>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace crass {

/// How `NormalEstimation` chooses the sign of the normals.
enum class NormalOrientation {
  /// Away from the centroid: with `orient`, each connected component is made
  /// consistent and then flipped so that most of its normals point away from the
  /// component's centroid (closed surfaces: body scans, spheres, tori).
  Outward,
  /// Towards `viewpoint`: with `orient`, per component, by majority (2.5D single-view
  /// scans, the viewpoint being the scanner).
  Viewpoint,
  /// The sign of the input's own normal, where it is finite and non-zero (to
  /// recompute directions only). With `orient`, points without one take the sign
  /// propagated along the spanning tree from the nearest point that has one, and
  /// components without any fall back to `Outward`.
  Keep,
};

/// Parameters of the normal estimation.
struct NormalEstimationParameters {
  using Orientation = NormalOrientation;

  /// Radius of the PCA neighbourhood of each point. Cloud units or AMD; default
  /// 2.5 AMD: about 20 neighbours on an evenly sampled surface, about 5 on a randomly
  /// sampled one (where the AMD is about half the spacing).
  Length radius = Length::amd(2.5);
  /// A point with fewer than this many neighbours within `radius` (itself not
  /// counted) uses its `min_neighbours` nearest instead, wherever they are. Default 5;
  /// values below 2 act as 2.
  int min_neighbours = 5;
  /// k of the orientation graph: each point is linked, both ways, to its
  /// `graph_neighbours` nearest queried points (taken from the radius neighbourhood
  /// when it holds that many, from a k-NN search otherwise, so gaps wider than
  /// `radius` are bridged as in Hoppe et al.'s k-NN graph). Default 8; values below 1
  /// act as 1.
  int graph_neighbours = 8;
  /// Orient the normals consistently (minimum spanning tree propagation, then the
  /// `orientation` rule per connected component). When false, the rule is applied to
  /// each point on its own (`Outward`: away from the centroid of all points; `Keep`:
  /// points without an input normal keep the PCA sign), which is cheaper but fails on
  /// non-convex shapes. Default true.
  bool orient = true;
  /// Which way the normals point. Default `Outward`.
  Orientation orientation = Orientation::Outward;
  /// The viewpoint of `Orientation::Viewpoint`, cloud coordinates. Default the origin.
  Eigen::Vector3d viewpoint = Eigen::Vector3d::Zero();
};

/// Estimates normals for clouds that arrive without them, and orients them
/// consistently.
///
/// Directions: PCA of each point's neighbours within `radius` (or of its
/// `min_neighbours` nearest, when the radius holds fewer), the point itself included;
/// the normal is the direction of least variance, the curvature the smallest
/// eigenvalue over the sum of the three (0 on a plane, at most 1/3).
///
/// Orientation (Hoppe et al. 1992): the k-NN graph linking each point to its
/// `graph_neighbours` nearest, weighted 1 - |n_i . n_j| (evaluated as the equally
/// ordered |n_i x n_j|^2, which keeps float precision for nearly parallel normals),
/// gets a minimum spanning forest (`crass::minimumSpanningForest`: Kruskal, ties
/// broken by the points' order in `*indices_`, so the forest is unique). Walking each
/// tree from its root (the component's first queried point), every child is flipped
/// when n_child . n_parent < 0, so the sign travels along the smoothest paths. The
/// relative orientation depends only on the forest, not on the root; the `orientation`
/// rule then fixes each component's sign. Cost O(n log n): a radius search per point,
/// plus a k-NN search where the radius holds fewer than max(min_neighbours, k) points
/// (parallel), then the forest over at most k n edges (serial, radix-sorted).
///
/// The output is the input cloud, every point in place and bit-identical except for
/// normal_x/y/z and curvature of the queried points (`*indices_`, all by default).
/// Queried points that are non-finite, or whose neighbours are degenerate (all
/// coincident), get NaN normals and curvature; points that are not queried are copied
/// unchanged. Neighbours are searched in the whole input, the orientation graph links
/// queried points only. The result does not depend on the thread count. An empty
/// cloud, fewer than three finite points, or an AMD that cannot be estimated give a
/// PCL_ERROR and the input unchanged.
///
/// Only point types with normals (the class is precompiled for pcl::PointNormal and
/// pcl::PointXYZRGBNormal).
///
/// \code
/// crass::NormalEstimation<pcl::PointNormal> ne;
/// ne.setInputCloud(scan);              // normals unset (NaN) or to be recomputed
/// auto p = ne.getParameters();
/// p.orientation = crass::NormalOrientation::Viewpoint;   // a single-view scan
/// p.viewpoint = Eigen::Vector3d(0.0, 0.0, 1000.0);
/// ne.setParameters(p);
/// ne.filter(*with_normals);            // same points, same order, normals set
/// \endcode
template <typename PointT>
class NormalEstimation : public pcl::Filter<PointT>, public FilterSettings<PointT, NormalEstimationParameters> {
  static_assert(pcl::traits::has_normal_v<PointT>, "crass::NormalEstimation needs a point type with normals");

public:
  using Ptr = std::shared_ptr<NormalEstimation<PointT>>;
  using ConstPtr = std::shared_ptr<const NormalEstimation<PointT>>;
  using Parameters = NormalEstimationParameters;
  using Orientation = NormalOrientation;
  using PointCloud = pcl::PointCloud<PointT>;
  using SearchPtr = typename pcl::search::Search<PointT>::Ptr;

  NormalEstimation() : pcl::Filter<PointT>(false) { this->filter_name_ = "NormalEstimation"; }

  /// Per input point, the connected component of the orientation graph it belongs to
  /// (0, 1, ... in the order of their first queried point), -1 where no normal was
  /// estimated. Filled by the last `filter` call; without `orient` no graph is built
  /// and every point with a normal is in component 0.
  const std::vector<int>&
  getComponentLabels() const
  {
    return component_labels_;
  }

  /// Number of connected components of the last `filter` call.
  std::size_t
  getComponentCount() const
  {
    return component_count_;
  }

  /// Width of the neighbour table (see getNeighbourTable): at least this many nearest
  /// points per point, default 24, the rim test's `neighbours`. The normals do not
  /// depend on it; a table wide enough to hold the PCA radius saves the radius
  /// searches, and one as wide as the rim test's saves that test its own search.
  void
  setNeighbourTableWidth(std::size_t width)
  {
    table_width_ = width;
  }

  /// The nearest points of every finite queried point (queried order, the point itself
  /// left out) found by the last `filter` call, null when it found none. Its rows hold
  /// max(min_neighbours, graph_neighbours, table width) points; the rim test can take them instead of
  /// searching again (`RobustBoundarySelection::setNeighbourTable`): positions do not
  /// move when normals are estimated.
  std::shared_ptr<const NeighbourTable>
  getNeighbourTable() const
  {
    return neighbours_;
  }

protected:
  using pcl::Filter<PointT>::applyFilter;
  void
  applyFilter(PointCloud& output) override;

private:
  /// The work of applyFilter, which turns what it throws into a PCL_ERROR.
  void
  estimate(PointCloud& output);

  std::vector<int> component_labels_;
  std::size_t component_count_ = 0;
  std::size_t table_width_ = 24;
  std::shared_ptr<NeighbourTable> neighbours_;
};

} // namespace crass

#ifdef CRASS_NO_PRECOMPILE
#include <crass/filters/impl/normal_estimation.hpp>
#endif
