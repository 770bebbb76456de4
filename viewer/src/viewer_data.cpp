#include <crass/viewer/viewer_data.h>

#include <crass/pipeline/maps_file.h>
#include <crass/viewer/run_report.h>

#include <crass/filters/amd_estimation.h>
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>
#include <crass/io/cloud_io.h>
#include <crass/io/point_conversion.h>
#include <crass/pipeline/errors.h>
#include <crass/pipeline/runner.h>
#include <crass/pipeline/stage_registry.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>

namespace crass {

const ViewerCavity*
ViewerData::findCavity(int id) const
{
  for (const ViewerCavity& c : cavities)
    if (c.report.id == id)
      return &c;
  return nullptr;
}

namespace {

constexpr double kDefaultWedgeAngleThreshold = 0.48 * EIGEN_PI; // BoundarySelectionParameters
constexpr double kDefaultDistanceThreshold = 0.3;               // AMD

pcl::PointCloud<pcl::PointNormal>::Ptr
emptyCloud()
{
  return std::make_shared<pcl::PointCloud<pcl::PointNormal>>();
}

double
estimateAmdOf(const pcl::PointCloud<pcl::PointNormal>::ConstPtr& cloud)
{
  const pcl::Indices finite = finiteIndices(*cloud);
  if (finite.size() < 2)
    return 0.0;
  const auto search = makeSearch<pcl::PointNormal>(cloud, finite);
  return estimateAmd(*cloud, finite, *search);
}

/// A stage entry of `name` with every key at its default, except those in `set`.
StageConfig
stageWith(const StageConfig* base, const std::string& name, const std::map<std::string, bool>& set)
{
  const StageInfo* info = findStage(name);
  if (!info)
    throw RunError("crass-view: this crass has no '" + name + "' stage");
  std::map<std::string, Value> values;
  for (const KeySpec& key : info->keys)
    values[key.name] = base ? base->get(key.name) : defaultValue(key);
  for (const auto& [key, value] : set)
    values.at(key).boolean = value;
  return StageConfig(name, base ? base->where() : std::string("crass-view"), values);
}

/// A note when a map (not empty) has values that were not computed.
void
noteNotComputed(ViewerData& data, const std::string& name, const std::vector<float>& values, const std::string& hint)
{
  const auto finite = [](float v) { return std::isfinite(v); };
  const auto computed = static_cast<std::size_t>(std::count_if(values.begin(), values.end(), finite));
  if (computed < values.size())
    data.notes.push_back(name + " computed for " + std::to_string(computed) + " of " + std::to_string(values.size()) +
                         " points (grey: not computed" + hint + ")");
}

} // namespace

void
collectCavities(ViewerData& data)
{
  std::map<int, ViewerCavity> by_id;
  for (ViewerCavity& c : data.cavities)
    by_id[c.report.id] = c;
  for (auto& [id, c] : by_id)
    c.points.clear();
  for (std::size_t i = 0; i < data.cavity.size(); ++i) {
    const int id = data.cavity[i];
    if (id < 0)
      continue;
    ViewerCavity& c = by_id[id];
    c.report.id = id;
    c.points.push_back(static_cast<pcl::index_t>(i));
  }
  data.cavities.clear();
  for (auto& [id, c] : by_id) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
    std::size_t count = 0;
    for (pcl::index_t i : c.points) {
      const pcl::PointNormal& p = (*data.cloud)[static_cast<std::size_t>(i)];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        continue;
      sum += positionOf(p);
      if (hasUsableNormal(p))
        normal += normalOf(p).normalized();
      ++count;
    }
    // The report's centroid is that of the same points; it is only needed when the
    // maps hold none of them.
    c.centre = count > 0 ? Eigen::Vector3d(sum / double(count)) : c.report.centroid;
    if (!c.centre.allFinite())
      c.centre.setZero();
    c.normal = Eigen::Vector3d::Zero();
    if (normal.norm() > 1e-12)
      c.normal = normal.normalized();
    c.radius = 0.0;
    for (pcl::index_t i : c.points) {
      const Eigen::Vector3d p = positionOf((*data.cloud)[static_cast<std::size_t>(i)]);
      if (p.allFinite())
        c.radius = std::max(c.radius, (p - c.centre).norm());
    }
    if (c.radius == 0.0)
      c.radius = 0.5 * c.report.diameter;
    data.cavities.push_back(c);
  }
}

namespace {

/// The points of `cloud` that the maps describe: all of them, or its finite ones
/// (crass drops non-finite points before the selection). Throws IoError when the maps
/// fit neither.
pcl::Indices
mappedPoints(const LoadedCloud& loaded, const PointMaps& maps, const ViewerInputs& inputs)
{
  const pcl::Indices finite = finiteIndices(*loaded.cloud);
  if (maps.size() == loaded.cloud->size()) {
    pcl::Indices used(maps.size());
    for (std::size_t i = 0; i < used.size(); ++i)
      used[i] = static_cast<pcl::index_t>(i);
    return used;
  }
  if (maps.size() == finite.size())
    return finite;
  throw IoError(inputs.maps, std::to_string(maps.size()) + " points, but " + inputs.cloud + " has " +
                                 std::to_string(loaded.cloud->size()) + " (" + std::to_string(finite.size()) +
                                 " finite): these are not its maps (or a pre-processing stage changed "
                                 "the points; "
                                 "view the cloud that stage wrote)");
}

/// The diagonal of the bounding box of the `used` points (0 for none).
double
extentOf(const LoadedCloud& loaded, const pcl::Indices& used)
{
  Eigen::AlignedBox3d box;
  for (pcl::index_t i : used)
    box.extend(positionOf((*loaded.cloud)[static_cast<std::size_t>(i)]));
  return box.isEmpty() ? 0.0 : box.diagonal().norm();
}

/// The viewer's cloud: the `used` points with their own normals, else the maps'; notes
/// how many took the maps' normals and how many lie elsewhere than in the maps.
void
copyMappedPoints(ViewerData& data,
                 const LoadedCloud& loaded,
                 const PointMaps& maps,
                 const pcl::Indices& used,
                 const ViewerInputs& inputs)
{
  data.cloud = emptyCloud();
  data.cloud->resize(used.size());
  std::size_t from_maps = 0, moved = 0;
  const double extent = extentOf(loaded, used);
  for (std::size_t k = 0; k < used.size(); ++k) {
    const pcl::PointXYZRGBNormal& src = (*loaded.cloud)[static_cast<std::size_t>(used[k])];
    const pcl::PointNormal& m = maps.points[k];
    pcl::PointNormal& p = (*data.cloud)[k];
    p.x = src.x;
    p.y = src.y;
    p.z = src.z;
    const bool own = loaded.has_normals && hasUsableNormal(src);
    p.normal_x = own ? src.normal_x : m.normal_x;
    p.normal_y = own ? src.normal_y : m.normal_y;
    p.normal_z = own ? src.normal_z : m.normal_z;
    p.curvature = 0.0f;
    from_maps += !own;
    if ((positionOf(src) - positionOf(m)).norm() > 1e-6 * extent)
      ++moved;
  }
  if (from_maps > 0 && !maps.has_normals)
    throw IoError(inputs.cloud, "the cloud has no normals (for " + std::to_string(from_maps) +
                                    " points) and neither has " + inputs.maps +
                                    "; give the cloud crass filled (it writes normals), or run without --maps");
  if (from_maps > 0)
    data.notes.push_back("normals of " + std::to_string(from_maps) + " points taken from " + inputs.maps);
  if (moved > 0)
    data.notes.push_back(std::to_string(moved) + " points of " + inputs.maps + " lie elsewhere than in " +
                         inputs.cloud + " (a smoothing stage before the selection?)");
  data.cloud->width = static_cast<std::uint32_t>(data.cloud->size());
  data.cloud->height = 1;
}

/// The run report's cavities (their status and kind), AMD and thresholds; throws
/// IoError when the maps name a cavity the report lacks.
void
applyRunReport(ViewerData& data, const ViewerInputs& inputs)
{
  const RunReport report = loadRunReport(inputs.report);
  std::set<int> ids;
  for (const ReportedCavity& c : report.cavities) {
    ViewerCavity v;
    v.report = c;
    v.kind = c.kind;
    data.cavities.push_back(v);
    ids.insert(c.id);
  }
  for (int id : data.cavity)
    if (id >= 0 && !ids.count(id))
      throw IoError(inputs.report, "no cavity " + std::to_string(id) + " although " + inputs.maps +
                                       " has one: not the report of the run that wrote these maps");
  data.has_status = true;
  data.amd = report.amd;
  data.wedge_angle_threshold = report.wedge_angle_threshold.value_or(kDefaultWedgeAngleThreshold);
  data.distance_threshold = report.distance_threshold.value_or(kDefaultDistanceThreshold * report.amd);
}

} // namespace

ViewerData
loadViewerData(const ViewerInputs& inputs)
{
  ViewerData data;
  data.source = "maps " + inputs.maps;
  const LoadedCloud loaded = loadCloud(inputs.cloud); // IoError names the file
  const PointMaps maps = loadMaps(inputs.maps);
  copyMappedPoints(data, loaded, maps, mappedPoints(loaded, maps, inputs), inputs);

  static_cast<MapsValues&>(data) = maps;
  noteNotComputed(data, "alpha_max", data.alpha_max,
                  "; fill with --set boundary_selection.all_wedge_angles=true for the "
                  "whole map");
  noteNotComputed(data, "empty_circle", data.empty_circle, "");
  noteNotComputed(data, "local_spacing", data.local_spacing, "");

  if (!inputs.report.empty())
    applyRunReport(data, inputs);
  if (!(data.amd > 0.0))
    data.amd = estimateAmdOf(data.cloud);
  collectCavities(data);

  data.patches = emptyCloud();
  data.truth = emptyCloud();
  if (!inputs.filled.empty())
    loadFilledCloud(data, inputs.filled);
  if (!inputs.truth.empty())
    loadTruthCloud(data, inputs.truth);
  return data;
}

void
loadFilledCloud(ViewerData& data, const std::string& path)
{
  const LoadedCloud filled = loadCloud(path);
  if (filled.cavity.empty())
    throw IoError(path, "no per-point `cavity` field, so the patch points cannot be told apart (a "
                        "filled cloud is what `crass fill` writes, as PLY, PCD or XYZ)");
  data.patches = emptyCloud();
  data.patch_cavity.clear();
  for (std::size_t i = 0; i < filled.cloud->size(); ++i)
    if (filled.cavity[i] >= 0) {
      const pcl::PointXYZRGBNormal& src = (*filled.cloud)[i];
      data.patches->push_back(convertPoint<pcl::PointNormal>(src));
      data.patch_cavity.push_back(filled.cavity[i]);
    }
  if (data.patches->empty())
    data.notes.push_back(path + " has no patch points (cavity >= 0)");
}

void
loadTruthCloud(ViewerData& data, const std::string& path)
{
  const LoadedCloud truth = loadCloud(path);
  data.truth = emptyCloud();
  for (const pcl::PointXYZRGBNormal& src : *truth.cloud) {
    data.truth->push_back(convertPoint<pcl::PointNormal>(src));
  }
}

ViewerData
runViewerPipeline(const std::string& cloud_path,
                  const PipelineConfig& config,
                  unsigned threads,
                  const StageCallback& stage_finished)
{
  // The configured stages, with the whole alpha_max map and a selection and a fill.
  std::vector<StageConfig> stages;
  bool selection_before_fill = false, have_fill = false;
  for (const StageConfig& s : config.stages) {
    if (s.stage() == "boundary_selection") {
      stages.push_back(stageWith(&s, "boundary_selection", {{"all_wedge_angles", true}}));
      selection_before_fill = selection_before_fill || !have_fill;
      continue;
    }
    if (s.stage() == "fill" && !have_fill) {
      if (!selection_before_fill)
        stages.push_back(stageWith(nullptr, "boundary_selection", {{"all_wedge_angles", true}}));
      selection_before_fill = true;
      have_fill = true;
    }
    stages.push_back(s);
  }
  if (!have_fill) {
    if (!selection_before_fill)
      stages.push_back(stageWith(nullptr, "boundary_selection", {{"all_wedge_angles", true}}));
    stages.push_back(stageWith(nullptr, "fill", {}));
  }

  // The runner's own loading, AMD, automatic normals and stages, writing nothing.
  PipelineConfig run_config = config;
  run_config.stages = stages;
  RunOptions options;
  options.threads = threads;
  options.stage_finished = stage_finished;
  LoadInfo info;
  RunState state = runStages(run_config, cloud_path, options, info);
  ViewerData data;
  if (!info.file_normals)
    data.notes.push_back(cloud_path + " has no normals: estimated as crass fill does");
  if (!state.selection)
    throw RunError(cloud_path + ": the pipeline ran no boundary selection");
  const PipelineCloud& selection_cloud = *state.selection->cloud;

  data.source = "pipeline " + config.file;
  data.amd = state.amd;
  data.cloud = emptyCloud();
  data.cloud->resize(selection_cloud.size());
  for (std::size_t i = 0; i < selection_cloud.size(); ++i) {
    const PipelinePoint& src = selection_cloud[i];
    (*data.cloud)[i] = convertPoint<pcl::PointNormal>(src);
  }
  static_cast<MapsValues&>(data) = mapsOf(state);
  // The pipeline mode shows the paper's maps only (viewer/README.md).
  data.empty_circle.clear();
  data.local_spacing.clear();
  data.strength.clear();
  for (const CavityReport& c : state.cavity_reports) {
    ViewerCavity v;
    v.report = c;
    data.cavities.push_back(v);
  }
  data.has_status = true;
  for (const StageConfig& s : stages)
    if (s.stage() == "boundary_selection") {
      data.wedge_angle_threshold = s.number("wedge_angle_threshold");
      data.distance_threshold = s.length("distance_threshold").resolve(state.amd);
    }
  collectCavities(data);

  data.patches = emptyCloud();
  for (std::size_t i = 0; i < state.cloud->size() && i < state.labels.size(); ++i)
    if (state.labels[i] >= 0) {
      const PipelinePoint& src = (*state.cloud)[i];
      data.patches->push_back(convertPoint<pcl::PointNormal>(src));
      data.patch_cavity.push_back(state.labels[i]);
    }
  data.truth = emptyCloud();
  return data;
}

} // namespace crass
