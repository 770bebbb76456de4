#include "report.h"

#include <crass/core/printable.h>
#include <crass/filters/amd_estimation.h>
#include <crass/filters/input_checks.h>
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>
#include <crass/io/atomic_file.h>
#include <crass/io/cloud_io.h>
#include <crass/pipeline/errors.h>
#include <crass/pipeline/runner.h>
#include <crass/pipeline/stage_registry.h>

#include <chrono>
#include <filesystem>

namespace crass {

namespace fs = std::filesystem;

std::string
expandOutputPattern(const std::string& pattern, const std::string& input)
{
  const fs::path in(input);
  const std::string dir = in.parent_path().empty() ? "." : in.parent_path().string();
  const std::string ext = in.extension().string();
  std::string out;
  for (std::size_t k = 0; k < pattern.size();) {
    const auto take = [&](const char* key, const std::string& value) {
      const std::size_t len = std::char_traits<char>::length(key);
      if (pattern.compare(k, len, key) != 0)
        return false;
      out += value;
      k += len;
      return true;
    };
    if (take("{stem}", in.stem().string()) || take("{name}", in.filename().string()) ||
        take("{ext}", ext.empty() ? ext : ext.substr(1)) || take("{dir}", dir))
      continue;
    out += pattern[k++];
  }
  return out;
}

Json
resolvedParameters(const PipelineConfig& config, double amd)
{
  Json out = Json::object();
  for (std::size_t k = 0; k < config.stages.size(); ++k) {
    const StageConfig& stage = config.stages[k];
    Json entry = stage.resolved(amd);
    entry.set("stage", Json::string(stage.stage()));
    out.set(std::to_string(k + 1) + " " + stage.stage(), entry);
  }
  return out;
}

namespace {

using Clock = std::chrono::steady_clock;

double
since(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool
samePath(const std::string& a, const std::string& b)
{
  std::error_code ea, eb;
  const fs::path pa = fs::weakly_canonical(a, ea);
  const fs::path pb = fs::weakly_canonical(b, eb);
  return !ea && !eb && pa == pb;
}

/// Turns a loaded scan into a fresh run state (non-finite points dropped).
RunState
prepareState(LoadedCloud loaded, const std::string& input, LoadInfo& info)
{
  info.format = loaded.format;
  info.input_points = loaded.cloud->size();
  RunState state;
  state.has_normals = loaded.has_normals;
  state.has_colour = loaded.has_colour;
  const pcl::Indices finite = finiteIndices(*loaded.cloud);
  info.non_finite = loaded.cloud->size() - finite.size();
  if (const std::string problem = inputProblem(*loaded.cloud, finite); !problem.empty())
    throw RunError((input == "-" ? std::string("standard input") : input) + ": " + problem);
  state.cloud = loaded.cloud;
  state.labels.assign(loaded.cloud->size(), -1);
  if (info.non_finite > 0)
    state.keepPoints(finite);
  state.cloud->width = static_cast<std::uint32_t>(state.cloud->size());
  state.cloud->height = 1;
  state.cloud->is_dense = true;
  if (state.has_normals) // a file may have normals for some points only (OBJ)
    for (const auto& p : *state.cloud)
      if (!hasUsableNormal(p)) {
        state.has_normals = false;
        state.notes.push_back("some points of the file have no normal: normals re-estimated");
        break;
      }
  return state;
}

/// Keeps a stage's time for the report and tells the caller.
void
recordStage(RunState& state, const RunOptions& options, const std::string& stage, Clock::time_point start)
{
  state.timings.emplace_back(stage, since(start));
  if (options.stage_finished)
    options.stage_finished(stage, state.timings.back().second);
}

/// Everything after loading: the AMD, the normals when missing, the configured stages.
void
runConfiguredStages(
    const PipelineConfig& config, RunState& state, const std::string& input, const RunOptions& options, LoadInfo& info)
{
  const auto record = [&](const std::string& stage, Clock::time_point start) {
    recordStage(state, options, stage, start);
  };
  state.threads = options.threads;
  state.progress = options.progress;
  state.overrides = config.cavities;
  if (state.cloud->size() < 10)
    throw RunError(input + ": " + std::to_string(state.cloud->size()) + " finite points; at least 10 are needed");

  auto t0 = Clock::now();
  if (config.amd.value)
    state.amd = *config.amd.value;
  else {
    AmdParameters p;
    p.sample_size = config.amd.sample_size;
    p.seed = config.amd.seed;
    state.amd = estimateAmd(*state.cloud, finiteIndices(*state.cloud), *state.search(), p);
  }
  record("amd", t0);
  if (!(state.amd > 0.0))
    throw RunError(input + ": cannot estimate the average minimum distance (all points duplicated?)");
  checkForAmd(config, state.amd); // lengths in cloud units, patch sizes: before any allocation

  // Normals: the file's, or estimated before the first stage unless that is a
  // normals stage of the config.
  info.file_normals = state.has_normals;
  if (!state.has_normals && (config.stages.empty() || config.stages.front().stage() != "normals")) {
    const StageInfo* normals = findStage("normals");
    t0 = Clock::now();
    normals->make(parseStageConfig(*normals, YAML::Node(YAML::NodeType::Map), "built-in default"))->run(state);
    record("normals (automatic)", t0);
  }

  for (std::size_t k = 0; k < config.stages.size(); ++k) {
    const StageConfig& sc = config.stages[k];
    t0 = Clock::now();
    findStage(sc.stage())->make(sc)->run(state);
    record(std::to_string(k + 1) + " " + sc.stage(), t0);
  }
}

/// The summary's counts from the final state of a run.
void
summarise(const RunState& state, const LoadInfo& info, ScanSummary& summary)
{
  summary.input_points = info.input_points;
  summary.non_finite = info.non_finite;
  summary.amd = state.amd;
  summary.normals_estimated = !info.file_normals && state.has_normals;
  summary.output_points = state.cloud->size();
  for (int label : state.labels)
    summary.added += label >= 0;
  summary.cavities = state.cavity_reports.size();
  for (const CavityReport& c : state.cavity_reports) {
    if (c.status == CavityStatus::Filled)
      ++summary.filled;
    else
      ++summary.skipped[toString(c.status)];
  }
}

Json
reportOf(const PipelineConfig& config, const RunState& state, const ScanSummary& summary, const LoadInfo& info)
{
  detail::ReportInput report;
  report.config = &config;
  report.state = &state;
  report.summary = &summary;
  report.format = info.format;
  report.normals_source = info.file_normals ? "file" : "estimated";
  return detail::buildReport(report);
}

} // namespace

RunState
runStages(const PipelineConfig& config, const std::string& input, const RunOptions& options, LoadInfo& info)
{
  const auto t0 = Clock::now();
  // loadCloud throws IoError naming the file.
  LoadedCloud loaded = options.input_format.empty() && input != "-"
                           ? loadCloud(input)
                           : loadCloud(input, formatFromName(options.input_format));
  RunState state = prepareState(std::move(loaded), input, info);
  recordStage(state, options, "load", t0);
  runConfiguredStages(config, state, input, options, info);
  return state;
}

CloudRun
runCloud(const PipelineConfig& config, LoadedCloud scan, const std::string& name, const RunOptions& options)
{
  const auto t0 = Clock::now();
  if (!scan.cloud)
    throw RunError(name + ": no cloud given");
  CloudRun run;
  run.summary.input = name;
  LoadInfo info;
  run.state = prepareState(std::move(scan), name, info);
  recordStage(run.state, options, "load", t0);
  runConfiguredStages(config, run.state, name, options, info);
  summarise(run.state, info, run.summary);
  run.summary.ok = true;
  run.summary.seconds = since(t0);
  run.report = reportOf(config, run.state, run.summary, info);
  return run;
}

ScanSummary
runScan(const PipelineConfig& config, const std::string& input, const RunOptions& options)
{
  const auto t_start = Clock::now();
  ScanSummary summary;
  summary.input = input;
  summary.cloud_path = options.cloud_path.empty() ? expandOutputPattern(config.outputs.cloud, input)
                                                  : options.cloud_path;
  summary.report_path = options.report_path.empty() ? expandOutputPattern(config.outputs.report, input)
                                                    : options.report_path;
  if (!options.maps_path.empty())
    summary.maps_path = options.maps_path;
  else if (!config.outputs.maps.empty())
    summary.maps_path = expandOutputPattern(config.outputs.maps, input);
  if (!options.write_report)
    summary.report_path.clear();
  bool cloud_written = false, maps_written = false;
  try {
    for (const std::string* out : {&summary.cloud_path, &summary.report_path, &summary.maps_path})
      if (!out->empty() && *out != "-" && input != "-" && samePath(*out, input))
        throw RunError(input + ": refusing to write an output over the input (" + *out + ")");
    if (summary.cloud_path.empty())
      throw RunError(input + ": the output path is empty");
    if (summary.cloud_path == summary.report_path || samePath(summary.cloud_path, summary.report_path) ||
        (!summary.maps_path.empty() &&
         (samePath(summary.maps_path, summary.cloud_path) || samePath(summary.maps_path, summary.report_path))))
      throw RunError(input + ": two outputs (cloud, report, maps) would be written to the same file");

    LoadInfo info;
    RunState state = runStages(config, input, options, info);
    summarise(state, info, summary);

    // Outputs, each atomic; the report last, so a report means the run succeeded.
    const auto t0 = Clock::now();
    SaveOptions save;
    save.normals = state.has_normals;
    save.colour = state.has_colour;
    save.cavity = &state.labels;
    if (summary.cloud_path == "-" || !options.cloud_format.empty())
      saveCloud(summary.cloud_path, *state.cloud, save,
                formatFromName(options.cloud_format.empty() ? "ply" : options.cloud_format));
    else
      saveCloud(summary.cloud_path, *state.cloud, save);
    cloud_written = true;
    if (!summary.maps_path.empty()) {
      detail::writeMaps(summary.maps_path, state);
      maps_written = true;
    }
    recordStage(state, options, "save", t0);

    const std::string text = reportOf(config, state, summary, info).dump();
    if (!summary.report_path.empty())
      writeFileAtomically(summary.report_path, [&](std::ostream& out) { out << text; });
    summary.ok = true;
  }
  catch (const std::exception& e) {
    summary.ok = false;
    summary.error = printable(e.what());
    summary.config_error = dynamic_cast<const ConfigError*>(&e) != nullptr;
    if (dynamic_cast<const std::bad_alloc*>(&e))
      summary.error = input + ": out of memory (" + summary.error + ")";
    summary.exception = std::current_exception();
    // A failed run leaves no partial result: remove what this run already wrote.
    std::error_code ignored;
    if (cloud_written && summary.cloud_path != "-")
      fs::remove(summary.cloud_path, ignored);
    if (maps_written)
      fs::remove(summary.maps_path, ignored);
  }
  summary.seconds = since(t_start);
  return summary;
}

} // namespace crass
