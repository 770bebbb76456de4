#pragma once

#include <crass/pipeline/config.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace crass {

/// Outputs that cannot be written as asked: two that name the same file, one that is
/// an input, an existing one without `overwrite`, a missing or read-only directory.
/// Raised before any work; the message is one line naming the paths.
class OutputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// How a run places and guards its outputs.
struct OutputPlanOptions {
  /// Outputs go under this directory, mirroring each input's directory relative to
  /// the common root of all inputs (created as needed); empty: next to each input.
  std::string output_dir;
  /// Replace existing outputs. Without it an existing output is an error, unless
  /// `skip_existing` and the scan's outputs are all there (then it is skipped).
  bool overwrite = false;
  /// Skip the inputs whose cloud and report (and maps, when configured) exist: a
  /// batch resumes where it stopped. The report is written last, so its presence
  /// means the scan finished.
  bool skip_existing = false;
  /// Explicit outputs of a single input (`crass fill -o OUT --report R`); "-" is
  /// standard output and is not checked. Empty: from the config's patterns.
  std::string cloud_path, report_path;
  /// Do not write a report (the cloud goes to standard output and no --report).
  bool no_report = false;
};

/// One input and where its outputs go.
struct PlannedScan {
  std::string input;
  std::string cloud, report, maps; ///< report and maps may be empty: not written
  /// Every output exists and `skip_existing` was given.
  bool skip = false;
};

/// Resolves every output of every input before any work and checks them, throwing
/// OutputError (one line) when:
/// - an output path is empty or a directory;
/// - two outputs (cloud, report, maps, of any input) name the same file, compared by
///   resolved absolute path and, for existing files, by device and inode (hard links);
/// - an output is one of the inputs;
/// - an output's directory is missing or not writable (under `output_dir` the mirrored
///   directories are created, after every check passed);
/// - an output exists, without `overwrite` (and not skipped by `skip_existing`).
///
/// Patterns (`outputs:`) expand {stem}, {name}, {ext} and {dir}; a relative result
/// lies in the input's output directory (`{dir}`: the input's directory, or its
/// mirror under `output_dir`), an absolute one is taken as is.
std::vector<PlannedScan>
planOutputs(const PipelineConfig& config, const std::vector<std::string>& inputs, const OutputPlanOptions& options);

} // namespace crass
