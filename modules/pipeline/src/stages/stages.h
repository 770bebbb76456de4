#pragma once

// The built-in stages, one source file each. Only the registry includes this.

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

/// The `method` key of the boundary and fill stages; ConfigError otherwise.
BoundaryMethod
boundaryMethod(const StageConfig& config);

/// The fill's `fit` key: band or paper; ConfigError otherwise.
FitMethod
fitMethod(const StageConfig& config);

/// A whole-number key of at least `min`; ConfigError otherwise.
std::size_t
count(const StageConfig& config, const std::string& key, double min);

/// A positive finite number key; ConfigError otherwise.
double
positive(const StageConfig& config, const std::string& key);

/// The patch keys shared by the fill stage and the `cavities:` overrides.
std::vector<KeySpec>
patchKeys();

/// Reports progress of `stage` when the state has a callback.
void
reportProgress(const RunState& state, const std::string& stage, double fraction);

} // namespace crass::stages
