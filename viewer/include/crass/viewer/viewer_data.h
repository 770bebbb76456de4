#pragma once

#include <crass/filters/cavity.h>
#include <crass/pipeline/config.h>
#include <crass/pipeline/maps_file.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace crass {

/// One cavity as the viewer shows it.
struct ViewerCavity {
  /// Id, status and detail, centroid, ... from the report or the pipeline run. When
  /// the status is unknown (maps without a report) it is Filled and `has_status` of
  /// the data is false.
  CavityReport report;
  /// What the loop is ("hole", "outer_rim", "opening", "sampling_gap",
  /// "open_fragment"), from the report; empty when the report does not say (older
  /// reports, the pipeline mode).
  std::string kind;
  /// Its boundary points (indices into ViewerData::cloud).
  pcl::Indices points;
  /// Where its label goes and how the camera frames it: the centroid of the
  /// boundary points (the report's when the maps have none), their mean normal, and
  /// the largest distance of a boundary point from the centroid.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  double radius = 0.0;

  bool
  filled() const
  {
    return report.status == CavityStatus::Filled;
  }
};

/// Everything `crass-view` shows, gathered from the files or from its own pipeline run.
/// No VTK here.
/// The maps (MapsValues, crass/pipeline/maps_file.h) are per point of `cloud`, all
/// empty when there are none; the robust test's maps are empty also in the pipeline
/// mode.
struct ViewerData : MapsValues {
  /// The points the maps refer to, with normals (never null after loading).
  pcl::PointCloud<pcl::PointNormal>::Ptr cloud;
  /// Cavities by increasing id.
  std::vector<ViewerCavity> cavities;
  /// The cavities' statuses are known (a report was read, or the pipeline ran fill).
  bool has_status = false;
  /// Patch points and the cavity each belongs to.
  pcl::PointCloud<pcl::PointNormal>::Ptr patches;
  std::vector<int> patch_cavity;
  /// The cut-away ground truth (empty without --truth).
  pcl::PointCloud<pcl::PointNormal>::Ptr truth;
  /// AMD, cloud units (0 when unknown) and the selection's thresholds, eps_bangle in
  /// radians and eps_dist in cloud units (NaN when unknown).
  double amd = 0.0;
  double wedge_angle_threshold = std::numeric_limits<double>::quiet_NaN();
  double distance_threshold = std::numeric_limits<double>::quiet_NaN();
  /// Where the maps came from ("maps FILE" or "pipeline CONFIG"), and notes for the
  /// user (printed on stderr).
  std::string source;
  std::vector<std::string> notes;

  bool
  hasMaps() const
  {
    return !alpha_max.empty();
  }

  /// The cavity with this id, or null.
  const ViewerCavity*
  findCavity(int id) const;
};

/// The files of the maps mode. `cloud` and `maps` are required; the others may be
/// empty.
struct ViewerInputs {
  std::string cloud;
  std::string maps;
  std::string report;
  std::string filled;
  std::string truth;
};

/// Loads the maps mode: the cloud (normals from the file, else from the maps), the
/// maps (their point count must equal the cloud's, or its count of finite points,
/// since crass drops non-finite points before the selection), the report's cavity
/// table when given, then the filled cloud and the truth. Throws IoError, one line
/// naming the file: unreadable files, a cloud without normals when the maps have none
/// either, maps whose point count does not match, a filled cloud without a `cavity`
/// field, a report whose cavity ids are not those of the maps.
ViewerData
loadViewerData(const ViewerInputs& inputs);

/// Progress of the pipeline mode: one call per finished stage.
using StageCallback = std::function<void(const std::string& stage, double seconds)>;

/// The pipeline mode: loads `cloud_path` and runs `config` on it as `crass fill`
/// does (non-finite points dropped, AMD, normals estimated when the file has none,
/// every stage), writing nothing, with boundary_selection.all_wedge_angles forced on
/// so the whole alpha_max map exists (a boundary_selection stage at its defaults is
/// inserted before `fill` when the configuration has none, and a `fill` stage at its
/// defaults is appended when it has none). The cavities and their gate statuses, the
/// patch points and the maps come from that run. Throws IoError for an unreadable
/// cloud and RunError when the pipeline cannot run on it.
ViewerData
runViewerPipeline(const std::string& cloud_path,
                  const PipelineConfig& config,
                  unsigned threads = 0,
                  const StageCallback& stage_finished = StageCallback());

/// Replaces the patch points with those of a filled cloud (the points whose `cavity`
/// field is >= 0). Throws IoError naming the file when it cannot be read or has no
/// `cavity` field.
void
loadFilledCloud(ViewerData& data, const std::string& path);

/// Loads the cut-away truth. Throws IoError naming the file.
void
loadTruthCloud(ViewerData& data, const std::string& path);

/// Groups the points of `data.cavity` into `data.cavities` (keeping the reports
/// already there, adding a row for every id that has none) and computes each
/// cavity's centre, normal and radius.
void
collectCavities(ViewerData& data);

} // namespace crass
