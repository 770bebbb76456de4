#include "stages/stages.h"

#include <crass/pipeline/stage_registry.h>

namespace crass {

const std::vector<StageInfo>&
builtinStages()
{
  // The one list of built-in stages, in the order `crass stages` shows them.
  static const std::vector<StageInfo> stages{stages::normals(),
                                             stages::voxelGrid(),
                                             stages::statisticalOutlierRemoval(),
                                             stages::radiusOutlierRemoval(),
                                             stages::smoothing(),
                                             stages::simplification(),
                                             stages::boundarySelection(),
                                             stages::fill()};
  return stages;
}

const StageInfo*
findStage(const std::string& name)
{
  for (const StageInfo& info : builtinStages())
    if (info.name == name)
      return &info;
  return nullptr;
}

namespace stages {

void
reportProgress(const RunState& state, const std::string& stage, double fraction)
{
  if (state.progress)
    state.progress(stage, fraction);
}

} // namespace stages
} // namespace crass
