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

/// Gives a crass filter (any `FilterSettings` subclass) what every stage shares: the
/// run's AMD and thread count, and the current cloud with the search shared over it.
template <typename FilterT>
void
configureFromState(FilterT& filter, RunState& state)
{
  filter.setAmd(state.amd);
  filter.setNumberOfThreads(state.threads);
  filter.setInputCloud(state.cloud);
  filter.setSearchMethod(state.search());
}

/// Reports progress of `stage` when the state has a callback.
void
reportProgress(const RunState& state, const std::string& stage, double fraction);

} // namespace crass::stages
