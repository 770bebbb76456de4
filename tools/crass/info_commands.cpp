#include "cli.h"
#include "commands.h"
#include "summary.h"

#include <crass/filters/amd_estimation.h>
#include <crass/filters/input_checks.h>
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>
#include <crass/io/cloud_io.h>
#include <crass/pipeline/parameter_docs.h>
#include <crass/pipeline/stage_registry.h>

#include <cstdio>

namespace crass::cli {

int
stagesCommand(const std::vector<std::string>& args)
{
  const Arguments a(args, {}, {"--markdown", "--help", "-h"});
  if (a.has("--help") || a.has("-h")) {
    std::printf("usage: crass stages [--markdown]\n\n"
                "Lists the configuration sections, the built-in pipeline stages and their keys, types,\n"
                "defaults and ranges. --markdown prints docs/parameters.md.\n");
    return kOk;
  }
  if (!a.positional().empty())
    throw UsageError("stages takes no arguments");
  std::fputs((a.has("--markdown") ? parameterMarkdown() : parameterListing()).c_str(), stdout);
  return kOk;
}

int
amdCommand(const std::vector<std::string>& args)
{
  const Arguments a(args, {"-c", "--set", "--format"}, {"--help", "-h"});
  if (a.has("--help") || a.has("-h")) {
    std::printf("usage: crass amd IN [-c CONFIG] [--set stage.key=value ...] [--format ply|pcd|obj|xyz]\n\n"
                "Prints the average minimum distance of IN and every parameter of the\n"
                "configuration (default: the built-in one, paper Table 6) resolved for it.\n"
                "IN \"-\" reads standard input in the format --format names.\n");
    return kOk;
  }
  if (a.positional().size() != 1)
    throw UsageError("amd needs exactly one input file");
  const PipelineConfig config = chooseConfig(a.value("-c"), a.values("--set"));
  const std::string& input = a.positional()[0];
  if (input == "-" && !a.has("--format"))
    throw UsageError("input \"-\" needs --format ply|pcd|obj|xyz");
  const LoadedCloud loaded = a.has("--format") ? loadCloud(input, formatFromName(a.value("--format")))
                                               : loadCloud(input);
  const pcl::Indices finite = finiteIndices(*loaded.cloud);
  if (const std::string problem = inputProblem(*loaded.cloud, finite); !problem.empty()) {
    std::fprintf(stderr, "crass amd: %s: %s\n", input.c_str(), problem.c_str());
    return kFailed;
  }
  AmdParameters p;
  p.sample_size = config.amd.sample_size;
  p.seed = config.amd.seed;
  const double amd = config.amd.value ? *config.amd.value
                                      : estimateAmd(*loaded.cloud, finite,
                                                    *makeSearch<pcl::PointXYZRGBNormal>(loaded.cloud, finite), p);
  if (!(amd > 0.0)) {
    std::fprintf(stderr, "crass amd: %s: cannot estimate the average minimum distance (%zu finite points)\n",
                 a.positional()[0].c_str(), finite.size());
    return kFailed;
  }
  checkForAmd(config, amd); // the lengths in cloud units, as a run would check them
  std::printf("%s: %zu points (%zu finite), %s, normals %s\n", a.positional()[0].c_str(), loaded.cloud->size(),
              finite.size(), loaded.format.c_str(), loaded.has_normals ? "from the file" : "missing");
  std::printf("AMD %.6g (%s, sample %zu, seed %llu)\n\n", amd, config.amd.value ? "fixed" : "estimated",
              config.amd.sample_size, static_cast<unsigned long long>(config.amd.seed));
  std::printf("%-22s %-26s %-14s %s\n", "stage", "key", "as configured", "resolved");
  for (const StageConfig& stage : config.stages) {
    const StageInfo* info = findStage(stage.stage());
    for (const KeySpec& k : info->keys) {
      const Value& v = stage.get(k.name);
      std::string given = describeValue(v, 1.0);
      if (v.type == KeyType::Length && v.length.isAmd())
        given = describeValue(v, 1.0) + " amd";
      std::printf("%-22s %-26s %-14s %s\n", stage.stage().c_str(), k.name.c_str(), given.c_str(),
                  describeValue(v, amd).c_str());
    }
  }
  return kOk;
}

} // namespace crass::cli
