#pragma once

// Human-readable lines about finished scans, shared by `fill` and `run`.

#include <crass/pipeline/runner.h>

#include <string>

namespace crass::cli {

/// "cavities 12, filled 10, skipped: open 1, covered 1; points added 5321; 1.23 s".
std::string
describeScan(const ScanSummary& s);

/// Loads -c CONFIG (or the embedded default) with the --set overrides.
PipelineConfig
chooseConfig(const std::string& path, const std::vector<std::string>& sets);

} // namespace crass::cli
