#pragma once

#include <crass/pipeline/stage.h>

#include <vector>

namespace crass {

/// The built-in stages, one explicit list (no static self-registration).
const std::vector<StageInfo>&
builtinStages();

/// The built-in stage called `name`, or null.
const StageInfo*
findStage(const std::string& name);

} // namespace crass
