#include "stages.h"

#include <crass/filters/plane_fit_smoothing.h>

#include <pcl/common/point_tests.h>
#include <pcl/search/kdtree.h>

namespace crass::stages {

namespace {

using P = PlaneFitSmoothingParameters;

const ParameterTable<P>&
smoothingTable()
{
  static const ParameterTable<P> rows{
      bindField<P>(KeySpec{"radius", KeyType::Length, "1.5 amd", "smoothing neighbourhood"}
                       .in(Range::above(0, 20))
                       .paper("r_preSmooth, r_postSmooth"),
                   "PlaneFitSmoothingParameters::radius", &P::radius),
      own<P>(KeySpec{"near_patches", KeyType::Length, "0",
                     "after fill: only patch points and measured points this close to them move (0: every point)"}
                 .in(Range::closed(0, 1000)))};
  return rows;
}

/// Plane-fit smoothing (paper Sec. 3.4, 3.8) of the whole cloud, or, after a fill,
/// only of the patch points and the measured points near them.
class SmoothingStage : public Stage {
public:
  explicit SmoothingStage(const StageConfig& config)
  : parameters_(build(smoothingTable(), config)), near_patches_(config.length("near_patches"))
  {}

  void
  run(RunState& state) const override
  {
    PlaneFitSmoothing<PipelinePoint> smooth;
    PlaneFitSmoothingParameters p = parameters_;
    p.update_normals = state.has_normals;
    smooth.setParameters(p);
    configureFromState(smooth, state);
    const double band = near_patches_.resolve(state.amd);
    if (band > 0.0)
      smooth.setIndices(bandAroundPatches(state, band));
    auto out = std::make_shared<PipelineCloud>();
    smooth.filter(*out);
    state.cloud = out;
  }

private:
  static pcl::IndicesPtr
  bandAroundPatches(const RunState& state, double band)
  {
    auto patch = std::make_shared<PipelineCloud>();
    for (std::size_t i = 0; i < state.labels.size(); ++i)
      if (state.labels[i] >= 0)
        patch->push_back((*state.cloud)[i]);
    auto indices = std::make_shared<pcl::Indices>();
    if (patch->empty())
      return indices;
    pcl::search::KdTree<PipelinePoint> tree;
    tree.setInputCloud(patch);
    pcl::Indices nn(1);
    std::vector<float> d2(1);
    const float band2 = static_cast<float>(band * band);
    for (std::size_t i = 0; i < state.cloud->size(); ++i) {
      const auto& p = (*state.cloud)[i];
      if (state.labels[i] >= 0 || (pcl::isXYZFinite(p) && tree.nearestKSearch(p, 1, nn, d2) == 1 && d2[0] <= band2))
        indices->push_back(static_cast<pcl::index_t>(i));
    }
    return indices;
  }

  PlaneFitSmoothingParameters parameters_;
  Length near_patches_;
};

} // namespace

StageInfo
smoothing()
{
  return {"smoothing", "plane-fit smoothing: project points onto the PCA plane of their neighbourhood (paper 3.4, 3.8)",
          specsOf(smoothingTable()), [](const StageConfig& c) { return std::make_unique<SmoothingStage>(c); }};
}

} // namespace crass::stages
