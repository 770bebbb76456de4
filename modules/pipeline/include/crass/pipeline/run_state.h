#pragma once

#include <crass/filters/cavity.h>
#include <crass/filters/cavity_filling.h>
#include <crass/filters/rim_maps.h>
#include <crass/pipeline/cavity_override.h>
#include <crass/io/json.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/search.h>

#include <functional>
#include <string>
#include <vector>

namespace crass {

/// The point type the pipeline works in: position, normal and colour.
using PipelinePoint = pcl::PointXYZRGBNormal;
using PipelineCloud = pcl::PointCloud<PipelinePoint>;

/// Progress of a long stage: fraction done in [0, 1].
using ProgressCallback = std::function<void(const std::string& stage, double fraction)>;

/// Everything the stages of one run share and hand on.
struct RunState {
  PipelineCloud::Ptr cloud;
  bool has_normals = false;
  bool has_colour = false;
  /// Per point: -1 for measured points, the cavity id for patch points.
  std::vector<int> labels;
  /// AMD of the input cloud (every "amd" length of every stage resolves against it).
  double amd = 0.0;
  unsigned threads = 0;
  ProgressCallback progress;

  /// The cloud the maps below refer to (the input of the last boundary selection).
  PipelineCloud::ConstPtr maps_cloud;
  /// Per-point maps of the last boundary selection (indexed like `maps_cloud`).
  std::vector<float> wedge_angles;
  std::vector<float> centroid_offsets;
  /// The robust selection's maps (null after the paper's selection).
  std::shared_ptr<const RimMaps> rim_maps;
  /// The method of the last boundary selection.
  BoundaryMethod boundary_method = BoundaryMethod::Robust;
  /// Boundary points of the last boundary selection, and whether one ran since the
  /// cloud last changed.
  pcl::Indices boundary;
  bool boundary_current = false;

  /// The config's per-cavity overrides, applied by the fill stage.
  std::vector<CavityOverride> overrides;
  /// The fill's per-cavity table, and the cavities' boundary sets (indices into
  /// `maps_cloud`).
  std::vector<CavityReport> cavities;
  std::vector<Cavity> cavity_sets;
  /// Resolved parameters per stage, timings, notes: copied into the run report.
  Json parameters = Json::object();
  std::vector<std::pair<std::string, double>> timings;
  std::vector<std::string> notes;

  /// A search structure over the finite points of `cloud`, built on first use and
  /// shared by every stage until the cloud changes.
  pcl::search::Search<PipelinePoint>::Ptr
  search();

  /// Keeps the points `kept` (in that order) and their labels. The maps keep
  /// referring to `maps_cloud`; the boundary is no longer current.
  void
  keepPoints(const pcl::Indices& kept);

private:
  pcl::search::Search<PipelinePoint>::Ptr search_;
  PipelineCloud::ConstPtr search_cloud_;
};

} // namespace crass
