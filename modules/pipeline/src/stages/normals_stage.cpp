#include "stages.h"

#include <crass/filters/normal_estimation.h>
#include <crass/pipeline/errors.h>

namespace crass::stages {

namespace {

using P = NormalEstimationParameters;

const ParameterTable<P>&
normalsTable()
{
  static const ParameterTable<P> rows{
      own<P>(
          KeySpec{"when", KeyType::Enum, "missing", "missing: only for files without normals; always: recompute"}.oneOf(
              {"missing", "always"})),
      bindField<P>(KeySpec{"radius", KeyType::Length, "2.5 amd", "PCA neighbourhood radius"}.in(Range::above(0, 20)),
                   "NormalEstimationParameters::radius", &P::radius),
      bindField<P>(KeySpec{"orient", KeyType::Boolean, "true", "propagate one orientation over each connected surface"},
                   "NormalEstimationParameters::orient", &P::orient),
      bindEnum<P>(KeySpec{"orientation", KeyType::Enum, "outward",
                          "outward (closed scans), viewpoint (2.5D scans, towards `viewpoint`), keep (the file's "
                          "signs)"},
                  "NormalEstimationParameters::orientation",
                  std::vector<std::pair<std::string, NormalOrientation>>{{"outward", NormalOrientation::Outward},
                                                                         {"viewpoint", NormalOrientation::Viewpoint},
                                                                         {"keep", NormalOrientation::Keep}},
                  &P::orientation),
      bindField<P>(KeySpec{"viewpoint", KeyType::Point, "[0, 0, 0]", "scanner position, for orientation: viewpoint"}.in(
                       Range::closed(-1e12, 1e12)),
                   "NormalEstimationParameters::viewpoint", &P::viewpoint)};
  return rows;
}

/// Normal estimation with consistent orientation, for scans without normals.
class NormalsStage : public Stage {
public:
  explicit NormalsStage(const StageConfig& config)
  : parameters_(build(normalsTable(), config)), always_(config.get("when").text == "always")
  {}

  void
  run(RunState& state) const override
  {
    if (state.has_normals && !always_)
      return;
    NormalEstimation<PipelinePoint> estimation;
    estimation.setParameters(parameters_);
    configureFromState(estimation, state);
    auto out = std::make_shared<PipelineCloud>();
    estimation.filter(*out);
    // On bad input the filter returns its input unchanged and finds no component.
    if (out->size() != state.cloud->size() || estimation.getComponentCount() == 0)
      throw RunError("normal estimation failed (too few points with neighbours?)");
    state.replaceNormals(out);
    state.has_normals = true;
    state.neighbours = estimation.getNeighbourTable();
    state.neighbours_cloud = state.cloud;
    state.notes.push_back("normals estimated (PCA radius " + std::to_string(parameters_.radius.resolve(state.amd)) +
                          ", " + (parameters_.orient ? "oriented consistently" : "not propagated") + ")");
  }

private:
  NormalEstimationParameters parameters_;
  bool always_;
};

} // namespace

StageInfo
normals()
{
  return {
      "normals",
      "estimate normals by PCA and orient them consistently (MST propagation); by default only when the file has none",
      specsOf(normalsTable()), [](const StageConfig& c) { return std::make_unique<NormalsStage>(c); }};
}

} // namespace crass::stages
