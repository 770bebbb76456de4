#pragma once

#include <crass/pipeline/cavity_override.h>
#include <crass/pipeline/stage.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace crass {

/// How the AMD of each scan is obtained (`amd:` section).
struct AmdSettings {
  std::size_t sample_size = 5000;
  std::uint64_t seed = 5489;
  /// A fixed AMD in cloud units instead of the estimate.
  std::optional<double> value;
};

/// Output paths (`outputs:` section). Patterns may use {stem} (input file name
/// without extension), {name} (with it), {ext} and {dir} (the input's directory).
struct OutputSettings {
  std::string cloud = "{stem}_filled.ply";
  std::string report = "{stem}_report.json";
  /// Per-point maps for the viewer (alpha_max, centroid offset, boundary, cavity);
  /// empty: not written.
  std::string maps;
};

/// A validated pipeline configuration.
struct PipelineConfig {
  /// The file it came from ("built-in default" for the embedded one).
  std::string file;
  AmdSettings amd;
  OutputSettings outputs;
  /// Input paths or glob patterns for `crass run` (`inputs:`).
  std::vector<std::string> inputs;
  std::vector<StageConfig> stages;
  std::vector<CavityOverride> cavities;
};

/// Parses and validates a configuration. `sets` are "stage.key=value",
/// "amd.key=value" or "outputs.key=value" overrides applied before validation (the
/// stage is the first pipeline entry of that name). Throws ConfigError.
PipelineConfig
parseConfig(const std::string& yaml_text, const std::string& file, const std::vector<std::string>& sets = {});

/// Reads `path` and parses it. Throws ConfigError (also for an unreadable file).
PipelineConfig
loadConfig(const std::string& path, const std::vector<std::string>& sets = {});

/// The text of config/default.yaml, embedded at build time.
const std::string&
defaultConfigText();

/// The top-level keys of a configuration.
const std::vector<std::string>&
configSections();

} // namespace crass
