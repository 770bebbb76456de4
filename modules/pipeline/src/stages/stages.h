#pragma once

// The built-in stages, one source file each. Only the registry includes this.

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

/// The patch keys shared by the fill stage and the `cavities:` overrides.
std::vector<KeySpec>
patchKeys();

/// Reports progress of `stage` when the state has a callback.
void
reportProgress(const RunState& state, const std::string& stage, double fraction);

} // namespace crass::stages
