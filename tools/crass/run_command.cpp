#include "cli.h"
#include "commands.h"
#include "progress.h"
#include "summary.h"

#include <crass/pipeline/errors.h>
#include <crass/pipeline/output_plan.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <thread>

#include <glob.h>

namespace crass::cli {

namespace {

/// Expands the config's input patterns (relative to the current directory).
std::vector<std::string>
expandInputs(const std::vector<std::string>& patterns)
{
  std::vector<std::string> out;
  for (const std::string& pattern : patterns) {
    glob_t g{};
    const int rc = ::glob(pattern.c_str(), 0, nullptr, &g);
    if (rc == 0)
      for (std::size_t k = 0; k < g.gl_pathc; ++k)
        out.emplace_back(g.gl_pathv[k]);
    else if (pattern.find_first_of("*?[") == std::string::npos)
      out.push_back(pattern); // a plain path: let the run report that it is missing
    globfree(&g);
  }
  return out;
}

} // namespace

int
runCommand(const std::vector<std::string>& args)
{
  const Arguments a(args, {"--jobs", "-j", "--threads", "--set", "--output-dir"},
                    {"--quiet", "-q", "--help", "-h", "--overwrite", "--skip-existing"});
  if (a.has("--help") || a.has("-h")) {
    std::printf("usage: crass run CONFIG [INPUTS ...] [--jobs N] [--threads N] [--set stage.key=value ...]\n"
                "                 [--output-dir DIR] [--overwrite | --skip-existing] [--quiet]\n\n"
                "Runs the pipeline of CONFIG on a batch: the INPUTS given, or the config's\n"
                "`inputs:` paths and glob patterns. --jobs scans run in parallel (default 1), each\n"
                "with --threads threads (default: the cores shared among the jobs). Outputs follow\n"
                "the config's `outputs:` patterns, next to each input, or under --output-dir in the\n"
                "inputs' directory tree (relative to their common root). Before any work every output\n"
                "is checked: none may be an input or another output; existing outputs are kept\n"
                "(an error) unless --overwrite, and --skip-existing skips the scans already done.\n"
                "A failed scan does not stop the others; the exit status is 1 when any failed, 2 when\n"
                "a value of the configuration was out of range for a scan (a length in cloud units,\n"
                "checked against the scan's AMD).\n");
    return kOk;
  }
  if (a.has("--overwrite") && a.has("--skip-existing"))
    throw UsageError("--overwrite and --skip-existing exclude each other");
  if (a.has("--output-dir") && a.value("--output-dir").empty())
    throw UsageError("--output-dir needs a directory, got an empty one");
  if (a.positional().empty())
    throw UsageError("run needs a configuration file");
  const PipelineConfig config = chooseConfig(a.positional()[0], a.values("--set"));
  std::vector<std::string> inputs(a.positional().begin() + 1, a.positional().end());
  if (inputs.empty())
    inputs = expandInputs(config.inputs);
  if (inputs.empty())
    throw UsageError("no inputs: give them on the command line or as `inputs:` in " + config.file);
  for (const std::string& input : inputs)
    if (input == "-" || input.empty())
      throw UsageError("run reads files; use crass fill - -o OUT --format F for standard input");

  // Every output of the batch resolved and checked before any work.
  OutputPlanOptions plan_options;
  plan_options.output_dir = a.value("--output-dir");
  plan_options.overwrite = a.has("--overwrite");
  plan_options.skip_existing = a.has("--skip-existing");
  const std::vector<PlannedScan> plan = planOutputs(config, inputs, plan_options);

  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const unsigned jobs = std::max(1u, std::min<unsigned>(a.count(a.has("-j") ? "-j" : "--jobs", 1),
                                                        static_cast<unsigned>(inputs.size())));
  const unsigned threads = a.count("--threads", std::max(1u, cores / jobs));
  Progress progress(a.has("--quiet") || a.has("-q") || jobs > 1);
  const bool quiet = a.has("--quiet") || a.has("-q");

  std::vector<ScanSummary> results(inputs.size());
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t k; (k = next++) < inputs.size();) {
      const std::string name = std::filesystem::path(inputs[k]).filename().string();
      if (plan[k].skip) {
        results[k].input = inputs[k];
        results[k].ok = true;
        results[k].cloud_path = plan[k].cloud;
        if (!quiet)
          std::fprintf(stderr, "%s: skipped, its outputs exist\n", name.c_str());
        continue;
      }
      RunOptions options;
      options.threads = threads;
      options.cloud_path = plan[k].cloud;
      options.report_path = plan[k].report;
      options.maps_path = plan[k].maps;
      options.write_report = !plan[k].report.empty();
      if (jobs == 1) {
        options.progress = [&](const std::string& stage, double f) { progress.update(stage, f); };
        options.stage_finished = [&](const std::string& stage, double s) { progress.finished(name, stage, s); };
      }
      results[k] = runScan(config, inputs[k], options);
      if (!quiet)
        std::fprintf(stderr, "%s: %s\n", name.c_str(),
                     results[k].ok ? "done" : ("FAILED: " + results[k].error).c_str());
    }
  };
  std::vector<std::thread> pool;
  for (unsigned j = 0; j < jobs; ++j)
    pool.emplace_back(worker);
  for (std::thread& t : pool)
    t.join();

  std::size_t failed = 0, skipped = 0;
  bool config_error = false;
  std::printf("%-32s %-6s %9s %9s %7s %7s %8s  %s\n", "input", "status", "points", "added", "found", "filled", "time s",
              "output / error");
  for (std::size_t k = 0; k < results.size(); ++k) {
    const ScanSummary& s = results[k];
    failed += !s.ok;
    config_error = config_error || s.config_error;
    skipped += plan[k].skip;
    const std::string name = std::filesystem::path(s.input).filename().string();
    if (plan[k].skip)
      std::printf("%-32s %-7s %8s %9s %7s %7s %8s  %s\n", name.c_str(), "skipped", "-", "-", "-", "-", "-",
                  s.cloud_path.c_str());
    else if (s.ok)
      std::printf("%-32s %-6s %9zu %9zu %7zu %7zu %8.2f  %s\n", name.c_str(), "ok", s.input_points, s.added, s.cavities,
                  s.filled, s.seconds, s.cloud_path.c_str());
    else
      std::printf("%-32s %-6s %9s %9s %7s %7s %8.2f  %s\n", name.c_str(), "FAILED", "-", "-", "-", "-", s.seconds,
                  s.error.c_str());
  }
  std::printf("%zu scans, %zu ok, %zu failed", results.size(), results.size() - failed - skipped, failed);
  if (skipped > 0)
    std::printf(", %zu skipped", skipped);
  std::printf("\n");
  return config_error ? kUsage : failed ? kFailed : kOk;
}

} // namespace crass::cli
