#include "stages.h"

#include <crass/filters/min_distance_simplification.h>

namespace crass::stages {

namespace {

using P = MinDistanceSimplificationParameters;

const ParameterTable<P>&
simplificationTable()
{
  static const ParameterTable<P> rows{
      bindField<P>(KeySpec{"min_distance", KeyType::Length, "0.5 amd",
                           "a point closer than this to an earlier kept point is dropped"}
                       .in(Range::above(0, 10))
                       .paper("d_preSimpl, d_postSimpl")
                       .ref("d_postSimpl < 1 amd (no measured point lost)"),
                   "MinDistanceSimplificationParameters::min_distance", &P::min_distance),
      own<P>(KeySpec{"patches_only", KeyType::Boolean, "false", "never drop a measured point, only patch points"})};
  return rows;
}

/// Minimum-distance simplification (paper Sec. 3.4, 3.8). Measured points come first
/// in the cloud, so they win every conflict with patch points.
class SimplificationStage : public Stage {
public:
  explicit SimplificationStage(const StageConfig& config)
  : parameters_(build(simplificationTable(), config)), patches_only_(config.boolean("patches_only"))
  {}

  void
  run(RunState& state) const override
  {
    MinDistanceSimplification<PipelinePoint> simplify;
    simplify.setParameters(parameters_);
    configureFromState(simplify, state);
    pcl::Indices kept;
    simplify.filter(kept);
    if (patches_only_) {
      // Every measured point stays; only patch points may go.
      pcl::Indices merged;
      std::size_t k = 0;
      for (std::size_t i = 0; i < state.cloud->size(); ++i) {
        const bool measured = state.labels.empty() || state.labels[i] < 0;
        const bool in_kept = k < kept.size() && static_cast<std::size_t>(kept[k]) == i;
        if (in_kept)
          ++k;
        if (measured || in_kept)
          merged.push_back(static_cast<pcl::index_t>(i));
      }
      kept.swap(merged);
    }
    state.keepPoints(kept);
  }

private:
  MinDistanceSimplificationParameters parameters_;
  bool patches_only_;
};

} // namespace

StageInfo
simplification()
{
  return {"simplification",
          "minimum-distance simplification: drop points closer than d to an earlier kept point (paper 3.4, 3.8)",
          specsOf(simplificationTable()),
          [](const StageConfig& c) { return std::make_unique<SimplificationStage>(c); }};
}

} // namespace crass::stages
