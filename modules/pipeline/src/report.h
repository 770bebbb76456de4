#pragma once

// Builds the JSON run report of one scan from the final run state.

#include <crass/pipeline/config.h>
#include <crass/pipeline/runner.h>

namespace crass::detail {

struct ReportInput {
  const PipelineConfig* config = nullptr;
  const RunState* state = nullptr;
  const ScanSummary* summary = nullptr;
  std::string format;
  std::string normals_source; // "file" or "estimated"
};

Json
buildReport(const ReportInput& in);

/// Writes the maps of `state` (alpha_max, centroid offset, boundary flag, cavity of
/// boundary points, the robust test's maps when it ran) for the cloud of its selection with
/// saveMaps (crass/pipeline/maps_file.h).
void
writeMaps(const std::string& path, const RunState& state);

} // namespace crass::detail
