// crass._core: the C++ side of the Python package `crass` (python/crass). The public
// functions, their argument checks and docstrings are in python/crass/__init__.py;
// this module converts arrays, releases the GIL and drives the same pipeline runner
// as the `crass` command.

#include "cloud_arrays.h"

#include <crass/filters/amd_estimation.h>
#include <crass/filters/point_access.h>
#include <crass/filters/search_factory.h>
#include <crass/io/cloud_io.h>
#include <crass/pipeline/cavity_override.h>
#include <crass/pipeline/config.h>
#include <crass/pipeline/errors.h>
#include <crass/pipeline/runner.h>
#include <crass/pipeline/stage_registry.h>

#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <limits>
#include <optional>

namespace crass::python {

namespace {

using namespace nb::literals;

/// The Python exception classes of crass._errors that crass's C++ errors become.
struct ErrorTypes {
  PyObject* config = nullptr;
  PyObject* io = nullptr;
  PyObject* run = nullptr;
};

/// Raises `type` (crass._errors.IoError) for `e`: its message and, as the attribute
/// file, the file it names (None for a failure of no one file).
void
raiseIoError(PyObject* type, const IoError& e)
{
  try {
    const nb::object error = nb::handle(type)(e.what(), e.file().empty() ? nb::none() : nb::cast(e.file()));
    PyErr_SetObject(type, error.ptr());
  }
  catch (nb::python_error& failed) { // building the exception failed: raise that
    failed.restore();
  }
  catch (const std::exception&) { // a C++ cast failed (a path that is no UTF-8): the message alone
    PyErr_SetString(type, e.what());
  }
}

/// Raises `type` (crass._errors.ConfigError) for `e`: its message and, as the
/// attributes file, line, stage and key, its place (None where it names none).
void
raiseConfigError(PyObject* type, const ConfigError& e)
{
  const ConfigPlace& p = e.place();
  const auto text = [](const std::string& s) { return s.empty() ? nb::none() : nb::cast(s); };
  try {
    const nb::object error = nb::handle(type)(e.what(), text(p.file), p.line > 0 ? nb::cast(p.line) : nb::none(),
                                              text(p.stage), text(p.key));
    PyErr_SetObject(type, error.ptr());
  }
  catch (nb::python_error& failed) { // building the exception failed: raise that
    failed.restore();
  }
}

void
registerErrors()
{
  const nb::module_ errors = nb::module_::import_("crass._errors");
  static ErrorTypes types; // module lifetime: the references are never dropped
  types.config = errors.attr("ConfigError").inc_ref().ptr();
  types.io = errors.attr("IoError").inc_ref().ptr();
  types.run = errors.attr("RunError").inc_ref().ptr();
  nb::register_exception_translator(
      [](const std::exception_ptr& failure, void* payload) {
        const auto* t = static_cast<const ErrorTypes*>(payload);
        try {
          std::rethrow_exception(failure);
        }
        catch (const ConfigError& e) {
          raiseConfigError(t->config, e);
        }
        catch (const IoError& e) {
          raiseIoError(t->io, e);
        }
        catch (const RunError& e) {
          PyErr_SetString(t->run, e.what());
        }
      },
      &types);
}

/// What a run reports as the input's format: "numpy float32" or "numpy float64".
std::string
numpyFormat(const InputArray& points)
{
  return "numpy " + checkRows(points, "points");
}

LoadedCloud
toScan(const InputArray& points, const std::optional<InputArray>& normals)
{
  LoadedCloud scan;
  scan.format = numpyFormat(points);
  scan.cloud = toCloud(points, normals ? &*normals : nullptr);
  scan.has_normals = normals.has_value();
  return scan;
}

RunOptions
runOptions(unsigned threads)
{
  RunOptions options;
  options.threads = threads;
  return options;
}

nb::tuple
fill(const InputArray& points,
     const std::optional<InputArray>& normals,
     const PipelineConfig& config,
     unsigned threads,
     const std::string& name)
{
  PipelineCloud::Ptr cloud;
  std::shared_ptr<std::vector<int>> labels;
  std::string report;
  bool has_normals = false;
  {
    nb::gil_scoped_release unlocked;
    CloudRun run = runCloud(config, toScan(points, normals), name, runOptions(threads));
    cloud = run.state.cloud;
    has_normals = run.state.has_normals;
    labels = std::make_shared<std::vector<int>>(std::move(run.state.labels));
    report = run.report.dump();
  }
  return nb::make_tuple(cloudRows(cloud, false), has_normals ? cloudRows(cloud, true) : nb::none(),
                        arrayView(labels->data(), {labels->size()}, {1}, labels), report);
}

/// A per-point float map of `n` values (NaN where the selection gave none).
nb::object
floatMap(std::vector<float> values, std::size_t n)
{
  values.resize(n, std::numeric_limits<float>::quiet_NaN());
  return vectorArray(std::move(values));
}

nb::dict
boundary(const InputArray& points,
         const std::optional<InputArray>& normals,
         const PipelineConfig& config,
         unsigned threads,
         const std::string& name)
{
  PipelineConfig until = config;
  const auto selection = std::find_if(until.stages.begin(), until.stages.end(),
                                      [](const StageConfig& s) { return s.stage() == "boundary_selection"; });
  if (selection == until.stages.end())
    throw ConfigError(config.file + ": the pipeline has no stage 'boundary_selection' (boundary() runs the "
                                    "pipeline up to it)",
                      ConfigPlace{config.file, 0, "boundary_selection", ""});
  until.stages.erase(selection + 1, until.stages.end());

  RunState state;
  {
    nb::gil_scoped_release unlocked;
    state = runCloud(until, toScan(points, normals), name, runOptions(threads)).state;
  }
  SelectionResult& result = *state.selection; // the run ended with the selection stage
  const std::size_t n = result.cloud->size();
  auto mask = std::make_shared<std::vector<std::uint8_t>>(n, 0);
  for (pcl::index_t i : result.boundary)
    (*mask)[static_cast<std::size_t>(i)] = 1;

  nb::dict maps;
  maps["method"] = result.method == BoundaryMethod::Robust ? "robust" : "paper";
  maps["amd"] = state.amd;
  maps["points"] = cloudRows(result.cloud, false);
  maps["normals"] = cloudRows(result.cloud, true);
  maps["boundary"] = arrayView(reinterpret_cast<const bool*>(mask->data()), {n}, {1}, mask);
  maps["alpha_max"] = floatMap(std::move(result.wedge_angles), n);
  maps["centroid_offset"] = floatMap(std::move(result.centroid_offsets), n);
  if (const auto& rim = result.rim_maps; rim && rim->size() == n) {
    maps["empty_circle"] = arrayView(rim->empty_circle.data(), {n}, {1}, rim);
    maps["local_spacing"] = arrayView(rim->local_spacing.data(), {n}, {1}, rim);
    maps["strength"] = arrayView(rim->strength.data(), {n}, {1}, rim);
    static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "void directions must be packed");
    maps["void_direction"] = arrayView(n ? rim->void_direction.front().data() : nullptr, {n, 3}, {3, 1}, rim);
  }
  return maps;
}

void
fillFile(const std::string& input,
         const std::string& output,
         const std::string& report,
         const PipelineConfig& config,
         unsigned threads)
{
  nb::gil_scoped_release unlocked;
  RunOptions options = runOptions(threads);
  options.cloud_path = output;
  options.report_path = report;
  const ScanSummary summary = runScan(config, input, options);
  if (summary.ok)
    return;
  if (summary.exception)
    std::rethrow_exception(summary.exception);
  throw RunError(summary.error);
}

double
amd(const InputArray& points, std::size_t sample_size, std::uint64_t seed)
{
  nb::gil_scoped_release unlocked;
  const PipelineCloud::Ptr cloud = toCloud(points, nullptr);
  const pcl::Indices all = finiteIndices(*cloud);
  AmdParameters p;
  p.sample_size = sample_size;
  p.seed = seed;
  return all.empty() ? 0.0 : estimateAmd(*cloud, all, *makeSearch<PipelinePoint>(cloud, all), p);
}

/// The unit a key's value is in, for stages().
const char*
unitOf(KeyType type)
{
  switch (type) {
  case KeyType::Length: return "cloud units, or \"<x> amd\"";
  case KeyType::Angle: return "radians, or \"<x> pi\" / \"<x> deg\"";
  case KeyType::Point: return "cloud units";
  default: return "";
  }
}

nb::list
keyTable(const std::vector<KeySpec>& keys)
{
  nb::list out;
  for (const KeySpec& k : keys) {
    nb::dict key;
    key["name"] = k.name;
    key["type"] = toString(k.type);
    key["default"] = k.default_value;
    key["unit"] = unitOf(k.type);
    key["range"] = k.range ? nb::cast(k.range->describe(k.type)) : nb::none();
    key["choices"] = k.choices;
    key["symbol"] = k.symbol.empty() ? nb::none() : nb::cast(k.symbol);
    key["reference"] = k.reference.empty() ? nb::none() : nb::cast(k.reference);
    key["doc"] = k.doc;
    out.append(key);
  }
  return out;
}

nb::list
stages()
{
  nb::list out;
  const auto add = [&](const std::string& name, const std::string& doc, const std::vector<KeySpec>& keys) {
    nb::dict stage;
    stage["name"] = name;
    stage["doc"] = doc;
    stage["keys"] = keyTable(keys);
    out.append(stage);
  };
  for (const StageInfo& s : builtinStages())
    add(s.name, s.doc, s.keys);
  add("cavities", "per-cavity overrides: select with id: N, sphere: {centre, radius} or box: {min, max}",
      cavityOverrideKeys());
  return out;
}

nb::dict
readCloud(const std::string& path)
{
  LoadedCloud loaded;
  {
    nb::gil_scoped_release unlocked;
    loaded = loadCloud(path);
  }
  nb::dict out;
  out["points"] = cloudRows(loaded.cloud, false);
  out["normals"] = loaded.has_normals ? cloudRows(loaded.cloud, true) : nb::none();
  out["cavity"] = loaded.cavity.empty() ? nb::none() : vectorArray(std::move(loaded.cavity));
  out["format"] = loaded.format;
  return out;
}

void
writeCloud(const std::string& path,
           const InputArray& points,
           const std::optional<InputArray>& normals,
           const std::optional<InputArray>& cavity,
           bool binary)
{
  nb::gil_scoped_release unlocked;
  const PipelineCloud::Ptr cloud = toCloud(points, normals ? &*normals : nullptr);
  std::vector<int> labels;
  SaveOptions options;
  options.normals = normals.has_value();
  options.binary = binary;
  if (cavity) {
    labels = toLabels(*cavity, cloud->size(), "cavity");
    options.cavity = &labels;
  }
  saveCloud(path, *cloud, options);
}

PipelineConfig
parseText(const std::optional<std::string>& text, const std::string& name, const std::vector<std::string>& sets)
{
  return text ? parseConfig(*text, name, sets) : parseConfig(defaultConfigText(), "built-in default", sets);
}

} // namespace

} // namespace crass::python

NB_MODULE(_core, m)
{
  namespace nb = nanobind;
  namespace py = crass::python;
  using namespace nb::literals;
  // As in the `crass` command: the library's warnings go into the report, not stderr.
  pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
  py::registerErrors();
  m.attr("__version__") = CRASS_VERSION_STRING;

  nb::class_<crass::PipelineConfig>(m, "Config", "A validated pipeline configuration (crass._core).")
      .def_prop_ro("file", [](const crass::PipelineConfig& c) { return c.file; })
      .def_prop_ro("stages", [](const crass::PipelineConfig& c) {
        std::vector<std::string> names;
        for (const crass::StageConfig& s : c.stages)
          names.push_back(s.stage());
        return names;
      });
  m.def("parse_config", &py::parseText, "text"_a.none(), "name"_a, "sets"_a,
        "Parses YAML text (None: the built-in default) named `name` in messages.");
  m.def("load_config", &crass::loadConfig, "path"_a, "sets"_a, "Reads and parses a YAML file.");
  m.def("default_config_text", &crass::defaultConfigText, "The text of config/default.yaml.");
  m.def("fill", &py::fill, "points"_a, "normals"_a.none(), "config"_a, "threads"_a, "name"_a,
        "Runs the pipeline: (points, normals, cavity, report JSON).");
  m.def("boundary", &py::boundary, "points"_a, "normals"_a.none(), "config"_a, "threads"_a, "name"_a,
        "Runs the pipeline up to its boundary_selection stage: the per-point maps.");
  m.def("fill_file", &py::fillFile, "input"_a, "output"_a, "report"_a, "config"_a, "threads"_a,
        "Fills one file as `crass fill` does.");
  m.def("amd", &py::amd, "points"_a, "sample_size"_a, "seed"_a, "The average minimum distance.");
  m.def("stages", &py::stages, "The built-in stages and their keys.");
  m.def("read_cloud", &py::readCloud, "path"_a, "Reads a cloud file with crass's readers.");
  m.def("write_cloud", &py::writeCloud, "path"_a, "points"_a, "normals"_a.none(), "cavity"_a.none(), "binary"_a,
        "Writes a cloud file with crass's writers (atomically).");
}
