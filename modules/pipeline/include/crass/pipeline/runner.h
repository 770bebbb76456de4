#pragma once

#include <crass/io/loaded_cloud.h>
#include <crass/pipeline/config.h>
#include <crass/pipeline/run_state.h>

#include <exception>
#include <map>
#include <string>

namespace crass {

/// Per-run options that are not part of the configuration.
struct RunOptions {
  /// Threads inside the scan's stages; 0 uses all cores.
  unsigned threads = 0;
  ProgressCallback progress;
  /// Called when a stage (load, amd, each configured stage, save) has finished.
  std::function<void(const std::string& stage, double seconds)> stage_finished;
  /// Explicit output paths (empty: the config's `outputs` patterns, see also
  /// planOutputs). A cloud path "-" writes to standard output in `cloud_format`.
  std::string cloud_path;
  std::string report_path;
  std::string maps_path;
  /// Write the JSON report (off when the cloud goes to standard output unasked).
  bool write_report = true;
  /// Input format when `input` is "-" (standard input), output format when
  /// `cloud_path` is "-"; else the extensions decide.
  std::string input_format, cloud_format;
};

/// What happened to one scan.
struct ScanSummary {
  std::string input;
  bool ok = false;
  /// One line: what went wrong (empty when ok).
  std::string error;
  /// The error is a configuration value this scan's AMD puts out of range (a length
  /// in cloud units, the patch samples per cavity): a usage error.
  bool config_error = false;
  std::string cloud_path, report_path, maps_path;
  std::size_t input_points = 0, non_finite = 0, output_points = 0, added = 0;
  std::size_t cavities = 0, filled = 0;
  /// Skipped cavities by reason ("open", "too_large", ...).
  std::map<std::string, std::size_t> skipped;
  double amd = 0.0;
  double seconds = 0.0;
  bool normals_estimated = false;
  /// The exception behind `error` (null when ok), for callers that rethrow it by
  /// type (the Python module raises IoError, RunError or ConfigError from it).
  std::exception_ptr exception;
};

/// What loading a scan found.
struct LoadInfo {
  std::string format;
  std::size_t input_points = 0;
  std::size_t non_finite = 0;
  /// The file had a normal for every point.
  bool file_normals = false;
};

/// Loads `input` (non-finite points dropped), estimates the AMD and the normals when
/// the file has none, and runs `config.stages`, writing nothing: the state `runScan`
/// saves, for programs that use it themselves (the viewer). Throws RunError or
/// IoError.
RunState
runStages(const PipelineConfig& config, const std::string& input, const RunOptions& options, LoadInfo& info);

/// What runCloud gives: the final state, and the summary and report that runScan
/// would write for a file (with no output paths).
struct CloudRun {
  RunState state;
  ScanSummary summary;
  Json report;
};

/// Runs the pipeline on a scan that is already in memory, as runScan runs it on a
/// file once loaded, and writes nothing: `scan` stands for what loadCloud returns
/// (its cloud is taken over; its `format` goes into the report), `name` for the
/// input path in messages and the report. The same input gives the same points,
/// labels and report (timings aside) as runScan on a file holding it. Throws
/// RunError.
///
/// \code
/// crass::LoadedCloud scan;
/// scan.cloud = cloud;        // pcl::PointCloud<pcl::PointXYZRGBNormal>::Ptr
/// scan.has_normals = true;
/// scan.format = "memory";
/// crass::CloudRun run = crass::runCloud(config, scan, "<memory>");
/// std::string json = run.report.dump();
/// \endcode
CloudRun
runCloud(const PipelineConfig& config,
         LoadedCloud scan,
         const std::string& name,
         const RunOptions& options = RunOptions());

/// Loads `input`, runs the configured stages and writes the filled cloud, the run
/// report and (when configured) the maps. Never throws: failures are in the
/// summary, and a failed run leaves no output file behind (outputs are written
/// atomically, and only after every stage succeeded). An output path equal to the
/// input is refused; planOutputs checks a whole batch before any work. Coordinates
/// beyond kMaxCoordinate are refused after loading (their squared distances overflow
/// float), and running out of memory is reported as such.
ScanSummary
runScan(const PipelineConfig& config, const std::string& input, const RunOptions& options = RunOptions());

/// Expands {stem}, {name}, {ext} and {dir} of an output pattern for `input`.
std::string
expandOutputPattern(const std::string& pattern, const std::string& input);

/// Every stage key of `config` resolved for a cloud with this AMD (the report's
/// `parameters`, and `crass amd`).
Json
resolvedParameters(const PipelineConfig& config, double amd);

} // namespace crass
