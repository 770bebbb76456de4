#include "stages.h"

#include <crass/filters/normal_estimation.h>
#include <crass/pipeline/errors.h>

namespace crass::stages {

namespace {

/// Normal estimation with consistent orientation, for scans without normals.
class NormalsStage : public Stage {
public:
  explicit NormalsStage(const StageConfig& config)
  : always_(config.get("when").text == "always"), where_(config.where())
  {
    parameters_.radius = config.length("radius");
    parameters_.orient = config.boolean("orient");
    const std::string& o = config.get("orientation").text;
    if (o == "outward")
      parameters_.orientation = NormalOrientation::Outward;
    else if (o == "viewpoint")
      parameters_.orientation = NormalOrientation::Viewpoint;
    else if (o == "keep")
      parameters_.orientation = NormalOrientation::Keep;
    else
      throw ConfigError(where_ + ": key 'orientation': expected outward, viewpoint or keep, got '" + o + "'");
    parameters_.viewpoint = config.get("viewpoint").point;
    const std::string& when = config.get("when").text;
    if (when != "always" && when != "missing")
      throw ConfigError(where_ + ": key 'when': expected missing or always, got '" + when + "'");
  }

  void
  run(RunState& state) const override
  {
    if (state.has_normals && !always_)
      return;
    NormalEstimation<PipelinePoint> estimation;
    estimation.setParameters(parameters_);
    estimation.setAmd(state.amd);
    estimation.setNumberOfThreads(state.threads);
    estimation.setInputCloud(state.cloud);
    estimation.setSearchMethod(state.search());
    auto out = std::make_shared<PipelineCloud>();
    estimation.filter(*out);
    // On bad input the filter returns its input unchanged and finds no component.
    if (out->size() != state.cloud->size() || estimation.getComponentCount() == 0)
      throw RunError("normal estimation failed (too few points with neighbours?)");
    state.cloud = out;
    state.has_normals = true;
    state.boundary_current = false;
    state.notes.push_back("normals estimated (PCA radius " + std::to_string(parameters_.radius.resolve(state.amd)) +
                          ", " + (parameters_.orient ? "oriented consistently" : "not propagated") + ")");
  }

private:
  NormalEstimationParameters parameters_;
  bool always_;
  std::string where_;
};

} // namespace

StageInfo
normals()
{
  return {"normals",
          "estimate normals by PCA and orient them consistently (MST propagation); by default only when the file has none",
          {{"when", KeyType::Text, "missing", "missing: only for files without normals; always: recompute"},
           {"radius", KeyType::Length, "2.5 amd", "PCA neighbourhood radius"},
           {"orient", KeyType::Boolean, "true", "propagate a consistent orientation over the surface"},
           {"orientation", KeyType::Text, "outward",
            "outward (closed scans), viewpoint (2.5D scans, towards `viewpoint`), keep (the file's signs)"},
           {"viewpoint", KeyType::Point, "[0, 0, 0]", "scanner position for orientation: viewpoint"}},
          [](const StageConfig& c) { return std::make_unique<NormalsStage>(c); }};
}

} // namespace crass::stages
