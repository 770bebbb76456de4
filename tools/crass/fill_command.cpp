#include "cli.h"
#include "commands.h"
#include "progress.h"
#include "summary.h"

#include <crass/io/cloud_io.h>
#include <crass/pipeline/errors.h>
#include <crass/pipeline/output_plan.h>

#include <cstdio>
#include <filesystem>

namespace crass::cli {

int
fillCommand(const std::vector<std::string>& args)
{
  const Arguments a(args, {"-o", "-c", "--set", "--threads", "--report", "--format"},
                    {"--quiet", "-q", "--help", "-h"});
  if (a.has("--help") || a.has("-h")) {
    std::printf("usage: crass fill IN -o OUT [-c CONFIG] [--set stage.key=value ...] [--threads N]\n"
                "                  [--report REPORT.json] [--format ply|pcd|obj|xyz] [--quiet]\n\n"
                "Fills the cavities of one scan. OUT's extension picks the format (.ply .pcd .obj\n"
                ".xyz); the report goes next to OUT as OUT_STEM_report.json unless --report is\n"
                "given. Without -c the built-in default configuration is used (config/default.yaml).\n"
                "IN or OUT \"-\" is standard input or output, in the format --format names; a cloud\n"
                "written to standard output has a report only with --report, and the summary goes\n"
                "to stderr. Every output is checked before the work starts: none may be the input or\n"
                "another output, and its directory must exist and be writable.\n");
    return kOk;
  }
  if (a.positional().size() != 1)
    throw UsageError("fill needs exactly one input file (got " + std::to_string(a.positional().size()) + ")");
  if (!a.has("-o"))
    throw UsageError("fill needs -o OUT");
  const std::string input = a.positional()[0];
  const std::string output = a.value("-o");
  if (output.empty())
    throw UsageError("-o needs a file name, got an empty one");
  if (input.empty())
    throw UsageError("the input file name is empty");
  const bool to_stdout = output == "-";
  const bool from_stdin = input == "-";
  const std::string format = a.value("--format");
  if ((to_stdout || from_stdin) && format.empty())
    throw UsageError(std::string(from_stdin ? "input" : "output") + " \"-\" needs --format ply|pcd|obj|xyz");
  if (!format.empty()) {
    try {
      formatFromName(format);
    }
    catch (const IoError& e) {
      throw UsageError(std::string("--format: ") + e.what());
    }
  }
  const PipelineConfig config = chooseConfig(a.value("-c"), a.values("--set"));

  // Every output resolved and checked before any work.
  OutputPlanOptions plan_options;
  plan_options.overwrite = true; // -o names the file: replacing it is what was asked
  plan_options.cloud_path = output;
  plan_options.report_path = a.value("--report");
  plan_options.no_report = to_stdout && !a.has("--report");
  if (a.has("--report") && plan_options.report_path.empty())
    throw UsageError("--report needs a file name, got an empty one");
  const PlannedScan plan = planOutputs(config, {input}, plan_options).front();

  RunOptions options;
  options.threads = a.count("--threads", 0);
  options.cloud_path = plan.cloud;
  options.report_path = plan.report;
  options.maps_path = plan.maps;
  options.write_report = !plan.report.empty();
  if (from_stdin)
    options.input_format = format;
  if (to_stdout)
    options.cloud_format = format;
  Progress progress(a.has("--quiet") || a.has("-q"));
  const std::string name = from_stdin ? "stdin" : std::filesystem::path(input).filename().string();
  options.progress = [&](const std::string& stage, double f) { progress.update(stage, f); };
  options.stage_finished = [&](const std::string& stage, double s) { progress.finished(name, stage, s); };

  const ScanSummary s = runScan(config, input, options);
  if (!s.ok) {
    std::fprintf(stderr, "crass fill: %s\n", s.error.c_str());
    return s.config_error ? kUsage : kFailed;
  }
  // With the cloud on stdout, the summary must not mix into it.
  FILE* text = to_stdout ? stderr : stdout;
  std::fprintf(text, "%s -> %s: %s\n", input.c_str(), s.cloud_path.c_str(), describeScan(s).c_str());
  if (!s.report_path.empty())
    std::fprintf(text, "report: %s\n", s.report_path.c_str());
  return kOk;
}

} // namespace crass::cli
