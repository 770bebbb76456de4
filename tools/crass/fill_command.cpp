#include "cli.h"
#include "commands.h"
#include "progress.h"
#include "summary.h"

#include <crass/pipeline/errors.h>

#include <cstdio>
#include <filesystem>

namespace crass::cli {

int
fillCommand(const std::vector<std::string>& args)
{
  const Arguments a(args, {"-o", "-c", "--set", "--threads", "--report"}, {"--quiet", "-q", "--help", "-h"});
  if (a.has("--help") || a.has("-h")) {
    std::printf("usage: crass fill IN -o OUT [-c CONFIG] [--set stage.key=value ...] [--threads N]\n"
                "                  [--report REPORT.json] [--quiet]\n\n"
                "Fills the cavities of one scan. OUT's extension picks the format (.ply .pcd .obj\n"
                ".xyz); the report goes next to OUT as OUT_STEM_report.json unless --report is\n"
                "given. Without -c the built-in default configuration is used (config/default.yaml).\n");
    return kOk;
  }
  if (a.positional().size() != 1)
    throw UsageError("fill needs exactly one input file (got " + std::to_string(a.positional().size()) + ")");
  if (!a.has("-o"))
    throw UsageError("fill needs -o OUT");
  const std::string input = a.positional()[0];
  const std::string output = a.value("-o");
  const PipelineConfig config = chooseConfig(a.value("-c"), a.values("--set"));

  RunOptions options;
  options.threads = a.count("--threads", 0);
  options.cloud_path = output;
  const std::filesystem::path out(output);
  options.report_path = a.value("--report", (out.parent_path() / (out.stem().string() + "_report.json")).string());
  Progress progress(a.has("--quiet") || a.has("-q"));
  const std::string name = std::filesystem::path(input).filename().string();
  options.progress = [&](const std::string& stage, double f) { progress.update(stage, f); };
  options.stage_finished = [&](const std::string& stage, double s) { progress.finished(name, stage, s); };

  const ScanSummary s = runScan(config, input, options);
  if (!s.ok) {
    std::fprintf(stderr, "crass fill: %s\n", s.error.c_str());
    return s.config_error ? kUsage : kFailed;
  }
  std::printf("%s -> %s: %s\n", input.c_str(), s.cloud_path.c_str(), describeScan(s).c_str());
  std::printf("report: %s\n", s.report_path.c_str());
  return kOk;
}

} // namespace crass::cli
