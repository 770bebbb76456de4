#pragma once

#include <crass/filters/amd_estimation.h>
#include <crass/pipeline/cavity_override.h>
#include <crass/pipeline/stage.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace crass {

/// How the AMD of each scan is obtained (`amd:` section): the estimate's sample size
/// and seed, or a fixed value.
struct AmdSettings : AmdParameters {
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

/// At most this many patch samples per cavity: the sampling grid of the largest
/// cavity the gate lets through, (max_cavity_diameter x (1 + uv_margin) /
/// sampling_step)^2, must stay below it (about 200 MB of samples per thread).
constexpr double kMaxPatchSamples = 4e6;

/// Parses and validates a configuration. `sets` are "stage.key=value",
/// "amd.key=value" or "outputs.key=value" overrides (the stage is the first pipeline
/// entry of that name); their errors name the override. Every value is checked
/// against its key's range, and the patch samples per cavity against
/// kMaxPatchSamples, as far as that does not depend on the scan's AMD (lengths in
/// cloud units: see `checkForAmd`). Throws ConfigError.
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

/// The keys of the `amd:` and `outputs:` sections.
const std::vector<KeySpec>&
amdKeys();
const std::vector<KeySpec>&
outputKeys();

/// What only the scan's AMD decides: lengths given in cloud units against their
/// ranges (which are in AMD), and the patch samples per cavity. The runner calls it
/// once the AMD is known, before any stage runs. Throws ConfigError naming the key.
void
checkForAmd(const PipelineConfig& config, double amd);

} // namespace crass
