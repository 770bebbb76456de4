#pragma once

// The built-in stages, one source file each. Only the registry and the config parser
// include this.

#include "../parameter_table.h"

#include <crass/filters/cavity_filling.h>
#include <crass/pipeline/stage.h>

namespace crass::stages {

StageInfo
normals();
StageInfo
voxelGrid();
StageInfo
statisticalOutlierRemoval();
StageInfo
radiusOutlierRemoval();
StageInfo
smoothing();
StageInfo
simplification();
StageInfo
boundarySelection();
StageInfo
fill();

/// The names of the boundary methods, for Enum keys.
const std::vector<std::pair<std::string, BoundaryMethod>>&
boundaryMethods();

/// The names of the fit methods, for Enum keys.
const std::vector<std::pair<std::string, FitMethod>>&
fitMethods();

/// The patch keys shared by the fill stage and the `cavities:` overrides.
const ParameterTable<PatchParameters>&
patchTable();

/// Reports progress of `stage` when the state has a callback.
void
reportProgress(const RunState& state, const std::string& stage, double fraction);

} // namespace crass::stages
