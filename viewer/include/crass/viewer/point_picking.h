#pragma once

#include <crass/viewer/viewer_data.h>

#include <pcl/search/kdtree.h>

#include <Eigen/Core>

#include <string>

namespace crass {

/// A picked point: a point of the cloud (with its maps) or a patch point.
struct PickResult {
  bool found = false;
  bool patch = false;
  /// Index into ViewerData::cloud, or into ViewerData::patches for a patch point.
  std::size_t index = 0;
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  /// Distance from the picked location to the point, cloud units.
  double distance = 0.0;
};

/// Finds the point nearest to a picked location (k-d trees over the cloud and the
/// patch points, built once).
class PointLocator {
public:
  explicit PointLocator(const ViewerData& data);

  /// The cloud point nearest to `location`, or the nearest patch point when
  /// `with_patches` and it is nearer. Not found when there are no points.
  PickResult
  nearest(const Eigen::Vector3d& location, bool with_patches) const;

private:
  const ViewerData& data_;
  pcl::search::KdTree<pcl::PointNormal> cloud_tree_;
  pcl::search::KdTree<pcl::PointNormal> patch_tree_;
  bool have_cloud_ = false, have_patches_ = false;
};

/// What picking prints: for a cloud point its index, coordinates, alpha_max (radians
/// and multiples of pi, or "not computed"), centroid offset (cloud units and AMD), the
/// empty-circle radius (local spacings) and local spacing (cloud units and AMD) where
/// the maps have them, whether it is a boundary point, its strength (where the maps
/// have it) and its cavity id with the cavity's status and kind; for a patch point its
/// index among the patch points, coordinates and cavity. One line.
std::string
describePick(const PickResult& pick, const ViewerData& data);

} // namespace crass
