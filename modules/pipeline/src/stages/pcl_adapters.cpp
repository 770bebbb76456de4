// Adapters for three PCL filters a scanning pipeline commonly runs before filling.

#include "stages.h"

#include <crass/pipeline/errors.h>

#include <pcl/filters/radius_outlier_removal.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>

namespace crass::stages {

namespace {

/// The PCL filters' keys belong to the stages (PCL has no parameter structs).
struct NoStruct {};

const ParameterTable<NoStruct>&
voxelGridTable()
{
  static const ParameterTable<NoStruct> rows{
      own<NoStruct>(KeySpec{"leaf_size", KeyType::Length, "1 amd", "edge of the voxels"}.in(Range::closed(0.1, 10)))};
  return rows;
}

const ParameterTable<NoStruct>&
statisticalTable()
{
  static const ParameterTable<NoStruct> rows{
      own<NoStruct>(KeySpec{"mean_k", KeyType::Integer, "16", "neighbours whose mean distance is compared"}.in(
          Range::closed(1, 1000))),
      own<NoStruct>(KeySpec{"stddev_multiplier", KeyType::Number, "2.0",
                            "points beyond mean + this many standard deviations are dropped"}
                        .in(Range::closed(0, 100)))};
  return rows;
}

const ParameterTable<NoStruct>&
radiusTable()
{
  static const ParameterTable<NoStruct> rows{
      own<NoStruct>(KeySpec{"radius", KeyType::Length, "2 amd", "search radius"}.in(Range::above(0, 20))),
      own<NoStruct>(KeySpec{"min_neighbours", KeyType::Integer, "4", "points with fewer neighbours are dropped"}.in(
          Range::closed(0, 1000)))};
  return rows;
}

bool
hasPatchPoints(const RunState& state)
{
  for (int label : state.labels)
    if (label >= 0)
      return true;
  return false;
}

class VoxelGridStage : public Stage {
public:
  explicit VoxelGridStage(const StageConfig& config) : leaf_(config.length("leaf_size")) {}

  void
  run(RunState& state) const override
  {
    if (hasPatchPoints(state))
      throw RunError("voxel_grid after fill would merge measured and patch points");
    const float leaf = static_cast<float>(leaf_.resolve(state.amd));
    pcl::VoxelGrid<PipelinePoint> grid;
    grid.setInputCloud(state.cloud);
    grid.setLeafSize(leaf, leaf, leaf);
    auto out = std::make_shared<PipelineCloud>();
    grid.filter(*out);
    if (state.has_normals) // averaged normals are no longer unit length
      for (auto& p : *out) {
        const float n = p.getNormalVector3fMap().norm();
        if (n > 0.0f)
          p.getNormalVector3fMap() /= n;
      }
    state.cloud = out;
    state.labels.assign(out->size(), -1);
    state.notes.push_back("voxel_grid replaced the measured points by voxel centroids");
  }

private:
  Length leaf_;
};

class StatisticalOutlierStage : public Stage {
public:
  explicit StatisticalOutlierStage(const StageConfig& config)
  : mean_k_(static_cast<int>(config.number("mean_k"))), stddev_(config.number("stddev_multiplier"))
  {}

  void
  run(RunState& state) const override
  {
    pcl::StatisticalOutlierRemoval<PipelinePoint> sor;
    sor.setInputCloud(state.cloud);
    sor.setMeanK(mean_k_);
    sor.setStddevMulThresh(stddev_);
    pcl::Indices kept;
    sor.filter(kept);
    state.keepPoints(kept);
  }

private:
  int mean_k_;
  double stddev_;
};

class RadiusOutlierStage : public Stage {
public:
  explicit RadiusOutlierStage(const StageConfig& config)
  : radius_(config.length("radius")), min_neighbours_(static_cast<int>(config.number("min_neighbours")))
  {}

  void
  run(RunState& state) const override
  {
    pcl::RadiusOutlierRemoval<PipelinePoint> ror;
    ror.setInputCloud(state.cloud);
    ror.setRadiusSearch(radius_.resolve(state.amd));
    ror.setMinNeighborsInRadius(min_neighbours_);
    pcl::Indices kept;
    ror.filter(kept);
    state.keepPoints(kept);
  }

private:
  Length radius_;
  int min_neighbours_;
};

} // namespace

StageInfo
voxelGrid()
{
  return {"voxel_grid", "PCL VoxelGrid: replace the points of each cubic voxel by their centroid (pre-processing only)",
          specsOf(voxelGridTable()), [](const StageConfig& c) { return std::make_unique<VoxelGridStage>(c); }};
}

StageInfo
statisticalOutlierRemoval()
{
  return {"statistical_outlier_removal",
          "PCL StatisticalOutlierRemoval: drop points whose mean neighbour distance is unusually large",
          specsOf(statisticalTable()),
          [](const StageConfig& c) { return std::make_unique<StatisticalOutlierStage>(c); }};
}

StageInfo
radiusOutlierRemoval()
{
  return {"radius_outlier_removal", "PCL RadiusOutlierRemoval: drop points with too few neighbours within a radius",
          specsOf(radiusTable()), [](const StageConfig& c) { return std::make_unique<RadiusOutlierStage>(c); }};
}

} // namespace crass::stages
