#pragma once

#include <crass/filters/cavity.h>
#include <crass/filters/cavity_filling.h>
#include <crass/filters/neighbour_table.h>
#include <crass/filters/rim_maps.h>
#include <crass/io/json.h>
#include <crass/pipeline/cavity_override.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/search.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace crass {

/// The point type the pipeline works in: position, normal and colour.
using PipelinePoint = pcl::PointXYZRGBNormal;
using PipelineCloud = pcl::PointCloud<PipelinePoint>;

/// Progress of a long stage: fraction done in [0, 1].
using ProgressCallback = std::function<void(const std::string& stage, double fraction)>;

/// What one boundary selection found on the cloud it ran on: the boundary points, the
/// per-point maps (indexed like `cloud`) and the loops a fill grouped the boundary into.
struct SelectionResult {
  /// The cloud the selection ran on; every index and map below refers to it.
  PipelineCloud::ConstPtr cloud;
  BoundaryMethod method = BoundaryMethod::Robust;
  /// The boundary points.
  pcl::Indices boundary;
  /// alpha_max (the paper's test) or the gap angle (the robust test) per point, and the
  /// centroid offsets (the paper's test only); NaN or missing where not computed.
  std::vector<float> wedge_angles;
  std::vector<float> centroid_offsets;
  /// The robust test's maps (null after the paper's test).
  std::shared_ptr<const RimMaps> rim_maps;
  /// The loops of the fill that used this boundary, each with its polyline and boundary
  /// set (empty until a fill ran).
  std::vector<Cavity> loops;
};

/// Everything the stages of one run share and hand on.
struct RunState {
  /// The current cloud. A stage that changes points installs a new cloud object and
  /// never edits this one in place: the shared search and the current selection are
  /// keyed on the object.
  PipelineCloud::Ptr cloud;
  bool has_normals = false;
  bool has_colour = false;
  /// Per point: -1 for measured points, the cavity id for patch points.
  std::vector<int> labels;
  /// AMD of the input cloud (every "amd" length of every stage resolves against it).
  double amd = 0.0;
  unsigned threads = 0;
  ProgressCallback progress;

  /// The last boundary selection (a boundary_selection stage's, or the one a fill ran
  /// itself), empty before the first. It stays when later stages change the cloud:
  /// the maps file, crass.boundary and the viewer show it after the fill.
  std::optional<SelectionResult> selection;

  /// The config's per-cavity overrides, applied by the fill stage.
  std::vector<CavityOverride> overrides;
  /// The last fill's table: one row per loop, with its status and why.
  std::vector<CavityReport> cavity_reports;
  /// Resolved parameters per stage, timings, notes: copied into the run report.
  Json parameters = Json::object();
  std::vector<std::pair<std::string, double>> timings;
  std::vector<std::string> notes;

  /// The nearest-neighbour table of the last normal estimation (rows for
  /// its `queries`) and the cloud it was found in: the rim test takes it while
  /// `cloud` is still that cloud, instead of searching again.
  std::shared_ptr<const NeighbourTable> neighbours;
  PipelineCloud::ConstPtr neighbours_cloud;

  /// A search structure over the finite points of `cloud`, built on first use and
  /// shared by every stage until the cloud changes.
  pcl::search::Search<PipelinePoint>::Ptr
  search();

  /// The last selection when it ran on the current cloud (a fill then uses its
  /// boundary), else null. Keyed on the cloud object like `search()`: every stage that
  /// changes points installs a new cloud, so no stage has to mark the selection stale.
  const SelectionResult*
  currentSelection() const;

  /// Keeps the points `kept` (in that order) and their labels, as a new cloud. The
  /// selection keeps referring to the cloud it ran on.
  void
  keepPoints(const pcl::Indices& kept);

  /// Installs `next`, which holds the points of `cloud` at the same positions in the
  /// same order with other normals, as the cloud: the search structure stays valid.
  void
  replaceNormals(PipelineCloud::Ptr next);

private:
  pcl::search::Search<PipelinePoint>::Ptr search_;
  PipelineCloud::ConstPtr search_cloud_;
};

} // namespace crass
